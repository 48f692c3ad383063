#pragma once
// What a campaign's results database says, as text, without what no two runs of a campaign
// share: the run ids (the order runs were stored in), the per-tick CPU and wall times and their
// percentiles. Two databases of the same campaign give the same text however the runs were
// spread over threads, processes or shards.

#include <sqlite3.h>

#include <string>
#include <vector>

namespace cli_tests {

inline std::string query_rows(sqlite3* db, const std::string& sql) {
  std::string out;
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) != SQLITE_OK)
    return "error: " + std::string(sqlite3_errmsg(db)) + "\n";
  while (sqlite3_step(st) == SQLITE_ROW) {
    for (int c = 0; c < sqlite3_column_count(st); ++c) {
      const auto* text = sqlite3_column_text(st, c);
      if (c > 0) out += '|';
      out += text ? reinterpret_cast<const char*>(text) : "NULL";
    }
    out += '\n';
  }
  sqlite3_finalize(st);
  return out;
}

// The columns of a table but those named in `without`, comma-separated, each prefixed.
inline std::string columns(sqlite3* db, const std::string& table, const std::string& prefix,
                           const std::vector<std::string>& without) {
  sqlite3_stmt* st = nullptr;
  std::string out;
  sqlite3_prepare_v2(db, ("PRAGMA table_info(" + table + ")").c_str(), -1, &st, nullptr);
  while (sqlite3_step(st) == SQLITE_ROW) {
    const std::string name = reinterpret_cast<const char*>(sqlite3_column_text(st, 1));
    bool skip = false;
    for (const std::string& w : without) skip = skip || w == name;
    if (skip) continue;
    if (!out.empty()) out += ", ";
    out += prefix;
    out += name;
  }
  sqlite3_finalize(st);
  return out;
}

inline std::string results_content(const std::string& file) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return "cannot open " + file;
  }
  const std::string key = "r.case_name, r.seed, r.onset, r.steered_by";
  std::string out = "runs\n" + query_rows(db, "SELECT " + columns(db, "runs", "r.", {"id"}) +
                                                  " FROM runs r ORDER BY 1, 2, 3, 4");
  out += "run_faults\n" +
         query_rows(db, "SELECT " + key + ", " + columns(db, "run_faults", "x.", {"run_id"}) +
                            " FROM run_faults x JOIN runs r ON r.id = x.run_id "
                            "ORDER BY 1, 2, 3, 4, x.n");
  for (const char* table : {"detections", "scores", "fault_scores", "actions"}) {
    const std::string t = table;
    out +=
        t + "\n" +
        query_rows(db, "SELECT " + key + ", " +
                           columns(db, t, "x.", {"run_id", "tick_cpu_p99_s", "tick_wall_p99_s"}) +
                           " FROM " + t +
                           " x JOIN runs r ON r.id = x.run_id ORDER BY 1, 2, 3, "
                           "4, x.diagnoser, x.rowid");
  }
  out += "ticks\n" + query_rows(db, "SELECT " + key +
                                        ", t.diagnoser, count(*) FROM timings t "
                                        "JOIN runs r ON r.id = t.run_id GROUP BY 1, 2, 3, 4, 5 "
                                        "ORDER BY 1, 2, 3, 4, 5");
  out += "aggregates\n" + query_rows(db,
                                     "SELECT * FROM aggregates WHERE figure NOT LIKE 'tick_%' "
                                     "ORDER BY diagnoser, case_name, figure");
  sqlite3_close(db);
  return out;
}

}  // namespace cli_tests
