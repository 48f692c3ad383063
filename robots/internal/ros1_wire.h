#pragma once
// ROS 1 serialization of the messages of robots/messages.h, walked by their one field
// description (robots/internal/message_fields.h). The wire format is roscpp's
// (wiki.ros.org/roscpp/Overview/MessagesSerializationAndAdaptingTypes, wiki.ros.org/msg):
// numbers little-endian at their width, bool one byte, a string its uint32 length and bytes, a
// variable-length array its uint32 count and elements, a fixed-length array its elements alone,
// time two uint32 (sec, nsec) and duration two int32 (sec, nsec >= 0).
//
// The messages hold times as int64 nanoseconds; the ROS type of such a field goes by its name:
// `stamp` (std_msgs/Header, actionlib_msgs/GoalID) and `clock` (rosgraph_msgs/Clock) are time,
// the others (jackal_msgs/Status's uptimes) duration. tests/robots/ros1_bag_test.cc checks every
// message against the definitions, and python3-rosbag reads the bags back.

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "base/error.h"
#include "robots/internal/message_fields.h"

namespace faultbench::robots::internal {

static_assert(std::endian::native == std::endian::little, "ROS 1 wire format is little-endian");

inline constexpr std::int64_t kNsPerSecond = 1'000'000'000;

// Whether an int64 nanosecond field is a ROS time (else a duration).
inline bool is_time_field(std::string_view name) { return name == "stamp" || name == "clock"; }

// Appends a message's serialization to a buffer.
class WireWriter {
 public:
  explicit WireWriter(std::string& out) : out_(out) {}

  template <class T>
  void operator()(const char* name, const T& value) {
    if constexpr (std::is_same_v<T, std::string>) {
      put(static_cast<std::uint32_t>(value.size()));
      out_.append(value);
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      put_time(name, value);
    } else if constexpr (std::is_same_v<T, bool>) {
      put(static_cast<std::uint8_t>(value ? 1 : 0));
    } else {
      static_assert(std::is_arithmetic_v<T>);
      put(value);
    }
  }
  template <class T, std::size_t N>
  void operator()(const char* name, const std::array<T, N>& values) {
    for (const T& x : values) (*this)(name, x);
  }
  template <class T>
  void operator()(const char* name, const std::vector<T>& values) {
    put(static_cast<std::uint32_t>(values.size()));
    for (const T& x : values) (*this)(name, x);
  }
  template <class T>
  void message_array(const char*, const std::vector<T>& elements) {
    put(static_cast<std::uint32_t>(elements.size()));
  }
  template <class T, std::size_t N>
  void message_array(const char*, const std::array<T, N>&) {}
  void enter(const char*) {}
  void enter(const char*, std::size_t) {}
  void leave() {}

 private:
  template <class T>
  void put(T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }
  void put_time(const char* name, std::int64_t ns) {
    // Floor division: a negative duration is a negative sec and a positive nsec, as ros::Duration.
    std::int64_t sec = ns / kNsPerSecond, nsec = ns % kNsPerSecond;
    if (nsec < 0) --sec, nsec += kNsPerSecond;
    if (is_time_field(name)) {
      if (sec < 0 || sec > UINT32_MAX)
        throw base::InputError(std::string(name) + ": " + std::to_string(ns) +
                               " ns is not a ROS time");
      put(static_cast<std::uint32_t>(sec));
      put(static_cast<std::uint32_t>(nsec));
    } else {
      if (sec < INT32_MIN || sec > INT32_MAX)
        throw base::InputError(std::string(name) + ": " + std::to_string(ns) +
                               " ns is not a ROS duration");
      put(static_cast<std::int32_t>(sec));
      put(static_cast<std::int32_t>(nsec));
    }
  }

  std::string& out_;
};

// Reads a message back from its serialization. Throws base::InputError naming `where` and the
// field when the bytes end early; finish() when bytes are left over (the bytes are of another
// type than the message read).
class WireReader {
 public:
  WireReader(std::string_view bytes, std::string where) : bytes_(bytes), where_(std::move(where)) {}

  template <class T>
  void operator()(const char* name, T& value) {
    if constexpr (std::is_same_v<T, std::string>) {
      const auto size = take<std::uint32_t>(name);
      need(size, name);
      value.assign(bytes_.substr(at_, size));
      at_ += size;
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      value = take_time(name);
    } else if constexpr (std::is_same_v<T, bool>) {
      value = take<std::uint8_t>(name) != 0;
    } else {
      static_assert(std::is_arithmetic_v<T>);
      value = take<T>(name);
    }
  }
  template <class T, std::size_t N>
  void operator()(const char* name, std::array<T, N>& values) {
    for (T& x : values) (*this)(name, x);
  }
  template <class T>
  void operator()(const char* name, std::vector<T>& values) {
    values.resize(take_count(name));
    for (std::size_t i = 0; i < values.size(); ++i) {
      T x{};
      (*this)(name, x);
      values[i] = x;
    }
  }
  template <class T>
  void message_array(const char* name, std::vector<T>& elements) {
    elements.resize(take_count(name));
  }
  template <class T, std::size_t N>
  void message_array(const char*, std::array<T, N>&) {}
  void enter(const char*) {}
  void enter(const char*, std::size_t) {}
  void leave() {}

  void finish() const {
    if (at_ != bytes_.size())
      throw base::InputError(where_ + ": " + std::to_string(bytes_.size() - at_) +
                             " bytes left over after the message");
  }

 private:
  void need(std::size_t n, const char* name) const {
    if (bytes_.size() - at_ < n)
      throw base::InputError(where_ + ": the message ends inside field " + name);
  }
  template <class T>
  T take(const char* name) {
    need(sizeof(T), name);
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  // An array's count, refused when more elements than bytes are left (each takes one at least).
  std::size_t take_count(const char* name) {
    const auto n = take<std::uint32_t>(name);
    need(n, name);
    return n;
  }
  std::int64_t take_time(const char* name) {
    if (is_time_field(name)) {
      const auto sec = take<std::uint32_t>(name);
      return sec * kNsPerSecond + take<std::uint32_t>(name);
    }
    const auto sec = take<std::int32_t>(name);
    return sec * kNsPerSecond + take<std::int32_t>(name);
  }

  std::string_view bytes_;
  std::size_t at_ = 0;
  std::string where_;
};

template <class M>
std::string ros1_serialize(const M& message) {
  std::string out;
  WireWriter writer(out);
  visit_fields(writer, message);
  return out;
}

// Reads `bytes` as a message of M's type; throws base::InputError naming `where`.
template <class M>
M ros1_deserialize(std::string_view bytes, const std::string& where) {
  M message{};
  WireReader reader(bytes, where);
  visit_fields(reader, message);
  reader.finish();
  return message;
}

}  // namespace faultbench::robots::internal
