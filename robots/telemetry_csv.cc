#include "robots/telemetry_csv.h"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstring>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "base/check.h"
#include "base/error.h"
#include "robots/internal/message_fields.h"

namespace faultbench::robots {

using internal::visit_fields;

namespace {

constexpr std::size_t kFlushBytes = 1 << 20;

// Shortest round-trip text (std::to_chars). Zero, most of the covariance columns, is written
// directly: "0", as std::to_chars writes +0.
template <std::floating_point F>
void append_number(std::string& out, F value) {
  if (value == F(0) && !std::signbit(value)) {
    out += '0';
    return;
  }
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, result.ptr);
}

template <std::integral I>
void append_number(std::string& out, I value) {
  char buf[24];
  const auto result = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(value));
  out.append(buf, result.ptr);
}

// RFC 4180 quoting, only when needed.
void append_text(std::string& out, const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) {
    out += text;
    return;
  }
  out += '"';
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

// Appends ",value" for every scalar field.
struct RowVisitor {
  std::string& out;
  std::size_t columns = 0;

  void scalar(bool v) { out += v ? "True" : "False"; }
  void scalar(const std::string& v) { append_text(out, v); }
  template <class T>
  void scalar(T v) {
    append_number(out, v);
  }
  template <class T>
  void operator()(const char*, const T& v) {
    out += ',';
    scalar(v);
    ++columns;
  }
  template <class T, std::size_t N>
  void operator()(const char*, const std::array<T, N>& values) {
    for (const T& v : values) (*this)("", v);
  }
  template <class T>
  void operator()(const char*, const std::vector<T>& values) {
    for (const T& v : values) (*this)("", v);
  }
  void enter(const char*) {}
  void enter(const char*, std::size_t) {}
  void leave() {}
};

// Appends ",field.<path>" for every scalar field.
struct HeaderVisitor {
  std::string& out;
  std::vector<std::string> prefix{"field."};
  std::size_t columns = 0;

  void column(const std::string& name) {
    out += ',';
    out += prefix.back();
    out += name;
    ++columns;
  }
  template <class T>
  void operator()(const char* name, const T&) {
    column(name);
  }
  template <class T, std::size_t N>
  void operator()(const char* name, const std::array<T, N>&) {
    for (std::size_t i = 0; i < N; ++i) column(name + std::to_string(i));
  }
  template <class T>
  void operator()(const char* name, const std::vector<T>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) column(name + std::to_string(i));
  }
  void enter(const char* name) { prefix.push_back(prefix.back() + name + "."); }
  void enter(const char* name, std::size_t index) {
    prefix.push_back(prefix.back() + name + std::to_string(index) + ".");
  }
  void leave() { prefix.pop_back(); }
};

// Every scalar field of a message as (column, cell), for padded rows: the column named as
// HeaderVisitor names it, the cell as RowVisitor writes it, but an empty string as `""`.
struct NamedCellVisitor {
  std::unordered_map<std::string, std::string>& cells;
  std::vector<std::string> prefix{"field."};

  void add(const std::string& name, const std::string& text) {
    cells.emplace(prefix.back() + name, text);
  }
  template <class T>
  void add_scalar(const std::string& name, const T& v) {
    std::string text;
    if constexpr (std::is_same_v<T, std::string>) {
      if (v.empty()) {
        text = "\"\"";
      } else {
        append_text(text, v);
      }
    } else {
      RowVisitor row{text};
      row.scalar(v);
    }
    add(name, text);
  }
  template <class T>
  void operator()(const char* name, const T& v) {
    add_scalar(name, v);
  }
  template <class T, std::size_t N>
  void operator()(const char* name, const std::array<T, N>& values) {
    for (std::size_t i = 0; i < N; ++i) add_scalar(name + std::to_string(i), values[i]);
  }
  template <class T>
  void operator()(const char* name, const std::vector<T>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) add_scalar(name + std::to_string(i), values[i]);
  }
  void enter(const char* name) { prefix.push_back(prefix.back() + name + "."); }
  void enter(const char* name, std::size_t index) {
    prefix.push_back(prefix.back() + name + std::to_string(index) + ".");
  }
  void leave() { prefix.pop_back(); }
};

// Grows `into` to hold, at every index, the longest array any of the messages has there: the
// shape whose header covers them all.
void widen(DiagnosticArray& into, const DiagnosticArray& m) {
  if (into.status.size() < m.status.size()) into.status.resize(m.status.size());
  for (std::size_t i = 0; i < m.status.size(); ++i) {
    if (into.status[i].values.size() < m.status[i].values.size()) {
      into.status[i].values.resize(m.status[i].values.size());
    }
  }
}
void widen(GoalStatusArray& into, const GoalStatusArray& m) {
  if (into.status_list.size() < m.status_list.size()) into.status_list.resize(m.status_list.size());
}

}  // namespace

bool has_variable_shape(const AnyMessage& msg) {
  return std::holds_alternative<DiagnosticArray>(msg) ||
         std::holds_alternative<GoalStatusArray>(msg);
}

std::string topic_csv_filename(std::string_view topic) {
  std::string name(topic);
  while (!name.empty() && name.front() == '/') name.erase(name.begin());
  for (char& c : name) {
    if (c == '/') c = '-';
  }
  return name + ".csv";
}

std::string csv_header(const AnyMessage& msg) {
  std::string out = "%time";
  HeaderVisitor v{out};
  std::visit([&](const auto& m) { visit_fields(v, m); }, msg);
  return out;
}

std::string csv_row(std::int64_t time_ns, const AnyMessage& msg) {
  std::string out;
  append_number(out, time_ns);
  RowVisitor v{out};
  std::visit([&](const auto& m) { visit_fields(v, m); }, msg);
  return out;
}

TopicCsvWriter::TopicCsvWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw base::InputError(path + ": cannot open for writing: " + std::strerror(errno));
  }
  buffer_.reserve(kFlushBytes + 4096);
}

TopicCsvWriter::~TopicCsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void TopicCsvWriter::write(std::int64_t time_ns, const AnyMessage& msg) {
  if (has_variable_shape(msg)) {
    FB_CHECK(held_.empty() || held_.front().message.index() == msg.index());
    held_.push_back({"", time_ns, msg});
    ++rows_;
    return;
  }
  if (rows_ == 0) {
    HeaderVisitor v{buffer_};
    buffer_ += "%time";
    std::visit([&](const auto& m) { visit_fields(v, m); }, msg);
    buffer_ += '\n';
    columns_ = v.columns;
  }
  append_number(buffer_, time_ns);
  RowVisitor v{buffer_};
  std::visit([&](const auto& m) { visit_fields(v, m); }, msg);
  buffer_ += '\n';
  // A publisher that changes a message's shape mid-stream is a bug: the header would lie.
  FB_CHECK(v.columns == columns_);
  ++rows_;
  if (buffer_.size() >= kFlushBytes) flush();
}

void TopicCsvWriter::flush() {
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    throw base::InputError(path_ + ": write failed: " + std::strerror(errno));
  }
  buffer_.clear();
}

void TopicCsvWriter::write_held() {
  if (held_.empty()) return;
  AnyMessage shape = held_.front().message;
  std::visit(
      [&](auto& wide) {
        using M = std::decay_t<decltype(wide)>;
        if constexpr (std::is_same_v<M, DiagnosticArray> || std::is_same_v<M, GoalStatusArray>) {
          for (const TopicMessage& m : held_) widen(wide, std::get<M>(m.message));
        }
      },
      shape);
  const std::string header = csv_header(shape);
  buffer_ += header;
  buffer_ += '\n';
  // The header's column names after %time, in order (field names hold no comma).
  std::vector<std::string> columns;
  for (std::size_t at = header.find(','); at != std::string::npos;) {
    const std::size_t next = header.find(',', at + 1);
    columns.push_back(header.substr(at + 1, next == std::string::npos ? next : next - at - 1));
    at = next;
  }
  std::unordered_map<std::string, std::string> cells;
  for (const TopicMessage& m : held_) {
    cells.clear();
    NamedCellVisitor v{cells};
    std::visit([&](const auto& message) { visit_fields(v, message); }, m.message);
    append_number(buffer_, m.time_ns);
    for (const std::string& column : columns) {
      buffer_ += ',';
      const auto it = cells.find(column);
      if (it != cells.end()) buffer_ += it->second;
    }
    buffer_ += '\n';
    if (buffer_.size() >= kFlushBytes) flush();
  }
  held_.clear();
}

void TopicCsvWriter::close() {
  if (file_ == nullptr) return;
  write_held();
  flush();
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) throw base::InputError(path_ + ": close failed: " + std::strerror(errno));
}

void TelemetryRecorder::record(const TopicMessage& msg) {
  auto& writer = writers_[msg.topic];
  if (!writer) {
    writer = std::make_unique<TopicCsvWriter>(directory_ + "/" + topic_csv_filename(msg.topic));
  }
  writer->write(msg.time_ns, msg.message);
}

void TelemetryRecorder::close() {
  for (auto& [topic, writer] : writers_) writer->close();
}

std::map<std::string, std::uint64_t> TelemetryRecorder::row_counts() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [topic, writer] : writers_) out[topic] = writer->rows();
  return out;
}

}  // namespace faultbench::robots
