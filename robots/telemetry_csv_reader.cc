#include "robots/telemetry_csv_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <concepts>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <system_error>
#include <unordered_map>

#include "base/error.h"
#include "robots/internal/message_fields.h"
#include "robots/telemetry_csv.h"
#include "robots/topics.h"

namespace faultbench::robots {

using internal::visit_fields;

namespace {

namespace fs = std::filesystem;

// A topic's file name spelt loosely: lower case, with '_' and '.' read as '-'.
std::string loose_file_name(std::string name) {
  for (char& c : name) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c == '_' || c == '.') c = '-';
  }
  return name;
}

// The known topic file an unknown CSV's name looks like ("odometry_filtered.csv" is
// "odometry-filtered.csv"), or "" when none does.
std::string known_file_like(const std::string& file) {
  const std::string loose = loose_file_name(fs::path(file).stem().string());
  for (const KnownTopic& known : known_topics()) {
    std::string name = topic_csv_filename(known.topic);
    if (loose_file_name(fs::path(name).stem().string()) == loose) return name;
  }
  return "";
}

std::string at_line(const std::string& file, std::size_t line) {
  return std::string(file).append(":").append(std::to_string(line));
}

// How many columns prefix0 suffix, prefix1 suffix, ... the header has.
std::size_t count_indexed(const std::unordered_map<std::string, std::size_t>& columns,
                          const std::string& prefix, const std::string& suffix) {
  std::size_t n = 0;
  while (columns.count(prefix + std::to_string(n) + suffix)) ++n;
  return n;
}

// Sizes the message arrays of a message as the header's columns say.
struct ArraySizer {
  const std::unordered_map<std::string, std::size_t>& columns;

  void operator()(GoalStatusArray& m) const {
    m.status_list.resize(count_indexed(columns, "field.status_list", ".status"));
  }
  void operator()(DiagnosticArray& m) const {
    m.status.resize(count_indexed(columns, "field.status", ".level"));
    for (std::size_t i = 0; i < m.status.size(); ++i) {
      const std::string prefix = std::string("field.status").append(std::to_string(i));
      m.status[i].values.resize(count_indexed(columns, prefix + ".values", ".key"));
    }
  }
  void operator()(PointCloud2& m) const {
    m.fields.resize(count_indexed(columns, "field.fields", ".name"));
  }
  template <class M>
  void operator()(M&) const {}
};

// Sizes the message arrays of a padded row (robots/telemetry_csv.h) as its cells say: an element
// is present when its first cell holds something, a quoted empty string included. A present
// element after an absent one is refused.
struct RowShapeSizer {
  const std::unordered_map<std::string, std::size_t>& columns;
  const std::vector<std::string>& cells;
  const std::vector<bool>& quoted;
  const std::string& where;

  bool filled(const std::string& column) const {
    const auto it = columns.find(column);
    return it != columns.end() && (!cells[it->second].empty() || quoted[it->second]);
  }
  // How many elements prefix0, prefix1 ... are present, judged by `first` (and `second`, for
  // an element whose first cell may be empty).
  std::size_t present(const std::string& prefix, const std::string& first,
                      const std::string& second = "") const {
    auto is_present = [&](std::size_t i) {
      const std::string element = prefix + std::to_string(i);
      return filled(element + first) || (!second.empty() && filled(element + second));
    };
    const std::size_t capacity = count_indexed(columns, prefix, first);
    std::size_t n = 0;
    while (n < capacity && is_present(n)) ++n;
    for (std::size_t i = n + 1; i < capacity; ++i) {
      if (is_present(i)) {
        throw base::InputError(std::string(where)
                                   .append(": ")
                                   .append(prefix)
                                   .append(std::to_string(i))
                                   .append(" is present after an absent ")
                                   .append(prefix)
                                   .append(std::to_string(n)));
      }
    }
    return n;
  }
  void operator()(GoalStatusArray& m) const {
    m.status_list.resize(present("field.status_list", ".status"));
  }
  void operator()(DiagnosticArray& m) const {
    m.status.resize(present("field.status", ".level"));
    for (std::size_t i = 0; i < m.status.size(); ++i) {
      const std::string prefix = std::string("field.status").append(std::to_string(i));
      m.status[i].values.resize(present(prefix + ".values", ".key", ".value"));
    }
  }
  template <class M>
  void operator()(M&) const {}
};

// Finds the column of every scalar field, in visitor order; sizes vectors of scalars by the
// header's columns.
struct PlanVisitor {
  const std::unordered_map<std::string, std::size_t>& columns;
  const std::string& file;
  std::vector<std::size_t>& plan;
  std::vector<std::string> prefix{"field."};

  void column(const std::string& name) {
    const std::string full = prefix.back() + name;
    const auto it = columns.find(full);
    if (it == columns.end()) {
      throw base::InputError(at_line(file, 1).append(": missing column ").append(full));
    }
    plan.push_back(it->second);
  }
  template <class T>
  void operator()(const char* name, T&) {
    column(name);
  }
  template <class T, std::size_t N>
  void operator()(const char* name, std::array<T, N>&) {
    for (std::size_t i = 0; i < N; ++i) column(name + std::to_string(i));
  }
  template <class T>
  void operator()(const char* name, std::vector<T>& values) {
    values.resize(count_indexed(columns, prefix.back() + name, ""));
    for (std::size_t i = 0; i < values.size(); ++i) column(name + std::to_string(i));
  }
  void enter(const char* name) { prefix.push_back(prefix.back() + name + "."); }
  void enter(const char* name, std::size_t index) {
    prefix.push_back(prefix.back() + name + std::to_string(index) + ".");
  }
  void leave() { prefix.pop_back(); }
};

template <class T>
bool parse_number(const std::string& text, T& out) {
  if constexpr (std::floating_point<T>) {
    // std::from_chars takes no leading '+', and reads inf, -inf and nan as written.
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+') ++begin;
    const auto r = std::from_chars(begin, end, out);
    return r.ec == std::errc() && r.ptr == end && begin != end;
  } else {
    long long wide = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), wide);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty()) return false;
    if (wide < static_cast<long long>(std::numeric_limits<T>::min()) ||
        wide > static_cast<long long>(std::numeric_limits<T>::max())) {
      return false;
    }
    out = static_cast<T>(wide);
    return true;
  }
}

// Fills the scalar fields from the row's cells, following the plan.
struct ApplyVisitor {
  const std::vector<std::string>& cells;
  const std::vector<std::size_t>& plan;
  const std::vector<std::string>& names;
  const std::string& where;
  std::size_t next = 0;

  [[noreturn]] void bad(std::size_t column, const char* what) const {
    throw base::InputError(std::string(where)
                               .append(": column ")
                               .append(names[column])
                               .append(": '")
                               .append(cells[column])
                               .append("' is not ")
                               .append(what));
  }
  void scalar(bool& v, std::size_t c) const {
    const std::string& s = cells[c];
    if (s == "True" || s == "true" || s == "1") {
      v = true;
    } else if (s == "False" || s == "false" || s == "0") {
      v = false;
    } else {
      bad(c, "a boolean");
    }
  }
  void scalar(std::string& v, std::size_t c) const { v = cells[c]; }
  template <class T>
  void scalar(T& v, std::size_t c) const {
    if (!parse_number(cells[c], v)) bad(c, "a number");
  }
  template <class T>
  void operator()(const char*, T& v) {
    scalar(v, plan[next++]);
  }
  template <class T, std::size_t N>
  void operator()(const char*, std::array<T, N>& values) {
    for (T& v : values) scalar(v, plan[next++]);
  }
  template <class T>
  void operator()(const char*, std::vector<T>& values) {
    for (auto&& v : values) {
      T value{};
      scalar(value, plan[next++]);
      v = value;
    }
  }
  void enter(const char*) {}
  void enter(const char*, std::size_t) {}
  void leave() {}
};

// Reads one CSV record: a line, joined with the next while a quote is open.
bool read_record(std::istream& in, std::string& record, std::size_t& line) {
  if (!std::getline(in, record)) return false;
  ++line;
  auto open_quotes = [](const std::string& s) {
    return std::count(s.begin(), s.end(), '"') % 2 != 0;
  };
  std::string more;
  while (open_quotes(record) && std::getline(in, more)) {
    ++line;
    record.append("\n").append(more);
  }
  if (!record.empty() && record.back() == '\r') record.pop_back();
  return true;
}

}  // namespace

std::vector<std::string> split_csv_line(const std::string& line, const std::string& where,
                                        std::vector<bool>* was_quoted) {
  std::vector<std::string> cells(1);
  if (was_quoted != nullptr) was_quoted->assign(1, false);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
      if (was_quoted != nullptr) was_quoted->back() = true;
    } else if (c == ',') {
      cells.emplace_back();
      if (was_quoted != nullptr) was_quoted->push_back(false);
    } else {
      cells.back() += c;
    }
  }
  if (quoted) throw base::InputError(where + ": unterminated quote");
  return cells;
}

const std::vector<KnownTopic>& known_topics() {
  static const std::vector<KnownTopic> kTopics = {
      {topics::kCmdDrive, Drive{}},
      {topics::kCmdVel, Twist{}},
      {topics::kVelocityControllerCmdVel, Twist{}},
      {topics::kWheelOdom, Odometry{}},
      {topics::kOdometryFiltered, Odometry{}},
      {topics::kFeedback, Feedback{}},
      {topics::kStatus, Status{}},
      {topics::kImu, Imu{}},
      {topics::kScan, LaserScan{}},
      {topics::kPoints, PointCloud2{}},
      {topics::kAmclPose, PoseWithCovarianceStamped{}},
      {topics::kMoveBaseStatus, GoalStatusArray{}},
      {topics::kMoveBaseCurrentGoal, PoseStamped{}},
      {topics::kMoveBaseFeedback, MoveBaseActionFeedback{}},
      {topics::kMoveBaseResult, MoveBaseActionResult{}},
      {topics::kDiagnostics, DiagnosticArray{}},
      {topics::kGroundTruth, Odometry{}},
  };
  return kTopics;
}

std::optional<AnyMessage> topic_prototype(const std::string& topic) {
  for (const KnownTopic& t : known_topics()) {
    if (t.topic == topic) return t.prototype;
  }
  return std::nullopt;
}

TopicCsvParser::TopicCsvParser(const AnyMessage& prototype, const std::vector<std::string>& columns,
                               const std::string& file)
    : prototype_(prototype), columns_(columns), file_(file) {
  if (columns.empty() || columns.front() != "%time") {
    throw base::InputError(at_line(file, 1).append(": the first column must be %time"));
  }
  for (std::size_t i = 0; i < columns.size(); ++i) index_.emplace(columns[i], i);
  std::visit(ArraySizer{index_}, prototype_);
  PlanVisitor v{index_, file, plan_};
  std::visit([&](auto& m) { visit_fields(v, m); }, prototype_);
}

const TopicCsvParser::Shape& TopicCsvParser::row_shape(const std::vector<std::string>& cells,
                                                       const std::vector<bool>& quoted,
                                                       const std::string& where) const {
  Shape shape{prototype_, {}};
  std::visit(RowShapeSizer{index_, cells, quoted, where}, shape.prototype);
  // The shape's key: the array sizes in visitor order, as the header of that shape.
  const std::string key = csv_header(shape.prototype);
  auto it = shapes_.find(key);
  if (it == shapes_.end()) {
    PlanVisitor v{index_, file_, shape.plan};
    std::visit([&](auto& m) { visit_fields(v, m); }, shape.prototype);
    it = shapes_.emplace(key, std::move(shape)).first;
  }
  return it->second;
}

TopicMessage TopicCsvParser::parse(const std::string& topic, const std::string& row,
                                   std::size_t line) const {
  const std::string where = at_line(file_, line);
  std::vector<bool> quoted;
  const std::vector<std::string> cells = split_csv_line(row, where, &quoted);
  if (cells.size() != columns_.size()) {
    throw base::InputError(std::string(where)
                               .append(": ")
                               .append(std::to_string(cells.size()))
                               .append(" cells, the header has ")
                               .append(std::to_string(columns_.size())));
  }
  const Shape* shape = has_variable_shape(prototype_) ? &row_shape(cells, quoted, where) : nullptr;
  TopicMessage out{topic, 0, shape != nullptr ? shape->prototype : prototype_};
  if (!parse_number(cells[0], out.time_ns)) {
    throw base::InputError(
        std::string(where).append(": %time '").append(cells[0]).append("' is not an integer"));
  }
  ApplyVisitor v{cells, shape != nullptr ? shape->plan : plan_, columns_, where};
  std::visit([&](auto& m) { visit_fields(v, m); }, out.message);
  return out;
}

struct TelemetryCsvReader::TopicFile {
  std::string topic;
  std::string path;
  std::ifstream in;
  std::optional<TopicCsvParser> parser;
  std::size_t line = 1;  // the header's
  std::optional<TopicMessage> head;

  void advance() {
    head.reset();
    std::string record;
    while (read_record(in, record, line)) {
      if (record.empty()) continue;
      head = parser->parse(topic, record, line);
      return;
    }
    if (in.bad()) throw base::InputError(path + ": read failed");
  }
};

TelemetryCsvReader::TelemetryCsvReader(const std::string& directory,
                                       const std::set<std::string>& topics,
                                       const std::map<std::string, std::string>& remap) {
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) {
    throw base::InputError(directory + ": not a telemetry directory");
  }
  std::set<std::string> matched;
  for (const KnownTopic& known : known_topics()) {
    const auto remapped = remap.find(known.topic);
    const std::string name =
        topic_csv_filename(remapped == remap.end() ? known.topic : remapped->second);
    const fs::path path = fs::path(directory) / name;
    std::error_code unreadable;
    if (!fs::exists(path, unreadable)) continue;
    matched.insert(name);
    if (!topics.empty() && !topics.count(known.topic)) continue;
    auto file = std::make_unique<TopicFile>();
    file->topic = known.topic;
    file->path = path.string();
    file->in.open(path, std::ios::binary);
    if (!file->in) throw base::InputError(file->path + ": cannot open");
    std::string header;
    std::size_t line = 0;
    if (!read_record(file->in, header, line)) {
      notes_.push_back(name + ": empty, skipped");
      continue;
    }
    file->parser.emplace(known.prototype, split_csv_line(header, at_line(file->path, 1)),
                         file->path);
    file->advance();
    files_.push_back(std::move(file));
  }
  std::vector<std::string> others;
  for (const auto& entry : fs::directory_iterator(directory, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".csv" && !matched.count(name)) others.push_back(name);
  }
  std::sort(others.begin(), others.end());
  for (const std::string& name : others) {
    const std::string known = known_file_like(name);
    notes_.push_back(name + ": unknown topic, skipped" +
                     (known.empty() ? "" : " (did you mean " + known + "?)"));
  }
}

TelemetryCsvReader::~TelemetryCsvReader() = default;

std::optional<TopicMessage> TelemetryCsvReader::next() {
  TopicFile* best = nullptr;
  for (const auto& file : files_) {
    if (file->head && (best == nullptr || file->head->time_ns < best->head->time_ns)) {
      best = file.get();
    }
  }
  if (best == nullptr) return std::nullopt;
  std::optional<TopicMessage> out = std::move(best->head);
  best->advance();
  return out;
}

std::vector<std::string> TelemetryCsvReader::topics() const {
  std::vector<std::string> out;
  for (const auto& file : files_) out.push_back(file->topic);
  return out;
}

}  // namespace faultbench::robots
