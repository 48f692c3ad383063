#include "robots/telemetry_bag.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <Eigen/Geometry>
#include <algorithm>

#include <condition_variable>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "base/check.h"
#include "base/error.h"
#include "robots/internal/ros1_wire.h"
#include "robots/ros1_types.h"
#include "robots/telemetry_csv_reader.h"
#include "robots/topics.h"

namespace faultbench::robots::internal {

// A message already serialized, with its type: what rosbag::Bag::write takes from us, as it takes
// a rosbag::MessageInstance when copying between bags.
struct SerializedMessage {
  const Ros1Type* type = nullptr;
  std::string bytes;
};

}  // namespace faultbench::robots::internal

namespace ros::message_traits {

using faultbench::robots::internal::SerializedMessage;

template <>
struct MD5Sum<SerializedMessage> {
  static const char* value(const SerializedMessage& m) { return m.type->md5sum.c_str(); }
};
template <>
struct DataType<SerializedMessage> {
  static const char* value(const SerializedMessage& m) { return m.type->datatype.c_str(); }
};
template <>
struct Definition<SerializedMessage> {
  static const char* value(const SerializedMessage& m) { return m.type->definition.c_str(); }
};

}  // namespace ros::message_traits

namespace ros::serialization {

using faultbench::robots::internal::SerializedMessage;

template <>
struct Serializer<SerializedMessage> {
  template <typename Stream>
  static void write(Stream& stream, const SerializedMessage& m) {
    std::memcpy(stream.advance(static_cast<std::uint32_t>(m.bytes.size())), m.bytes.data(),
                m.bytes.size());
  }
  // NOLINTNEXTLINE(readability-identifier-naming): the name roscpp's serialization calls.
  static std::uint32_t serializedLength(const SerializedMessage& m) {
    return static_cast<std::uint32_t>(m.bytes.size());
  }
};

}  // namespace ros::serialization

namespace faultbench::robots {

namespace {

std::string strip_slash(const std::string& topic) {
  return topic.substr(topic.find_first_not_of('/') == std::string::npos
                          ? topic.size()
                          : topic.find_first_not_of('/'));
}

// A telemetry topic's place in known_topics(), the order of equal times.
std::size_t topic_rank(const std::string& topic) {
  const std::vector<KnownTopic>& known = known_topics();
  for (std::size_t i = 0; i < known.size(); ++i) {
    if (known[i].topic == topic) return i;
  }
  return known.size();
}

ros::Time bag_time(std::int64_t time_ns) {
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(std::max<std::int64_t>(time_ns, 1)));
  return t;
}

// rosbag::Bag makes a pluginlib class loader for its encryptor when it is made and opened, and
// drops it when it is destroyed; that registry is not thread-safe, and a campaign records runs
// on several threads. Every bag is therefore made, opened, closed and destroyed under one lock.
std::mutex& bag_library_mutex() {
  static std::mutex mutex;
  return mutex;
}

struct BagDeleter {
  void operator()(rosbag::Bag* bag) const {
    const std::lock_guard<std::mutex> lock(bag_library_mutex());
    delete bag;
  }
};
using BagPtr = std::unique_ptr<rosbag::Bag, BagDeleter>;

// Throws rosbag::BagException as rosbag::Bag::open does.
BagPtr open_bag(const std::string& path, rosbag::bagmode::BagMode mode) {
  const std::lock_guard<std::mutex> lock(bag_library_mutex());
  auto bag = std::make_unique<rosbag::Bag>();
  bag->open(path, mode);
  return BagPtr(bag.release());
}

void close_bag(rosbag::Bag& bag) {
  const std::lock_guard<std::mutex> lock(bag_library_mutex());
  bag.close();
}

Eigen::Isometry3d isometry(const Vector3& p, const Quaternion& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  return X;
}

Transform transform_of(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  const Eigen::Vector3d p = X.translation();
  return {{p.x(), p.y(), p.z()}, {q.x(), q.y(), q.z(), q.w()}};
}

// Fields set one by one: GCC 12 sees a nested aggregate temporary's strings as uninitialised.
TransformStamped stamped(std::int64_t stamp_ns, const std::string& parent, const std::string& child,
                         const Eigen::Isometry3d& X) {
  TransformStamped t;
  t.header.stamp_ns = stamp_ns;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform = transform_of(X);
  return t;
}

// A wheel joint of the URDF and the side whose encoder it reads (0 left, 1 right: REP 103's y
// points left).
struct Wheel {
  Joint joint;
  std::size_t side = 0;
};

}  // namespace

// The bag file, written on a thread of its own: rosbag_storage seeks the file before every
// message (three to four system calls each, 10 us here), which would otherwise double a run's
// time. One thread writes in the order given, so the bytes are those of writing inline.
class BagFile {
 public:
  explicit BagFile(const std::string& path) : path_(path) {
    try {
      bag_ = open_bag(path, rosbag::bagmode::Write);
    } catch (const rosbag::BagException& e) {
      throw base::InputError(path + ": cannot write the bag: " + e.what());
    }
    worker_ = std::thread([this] { drain(); });
  }
  ~BagFile() {
    stop();
    try {
      close_bag(*bag_);
    } catch (const std::exception&) {  // a bag given up on: its error was reported, or will not be
    }
  }
  BagFile(const BagFile&) = delete;
  BagFile& operator=(const BagFile&) = delete;

  void write(std::string topic, std::int64_t time_ns, const Ros1Type& type, std::string bytes) {
    std::unique_lock<std::mutex> lock(mutex_);
    not_full_.wait(lock, [this] { return queue_.size() < kQueued || !error_.empty(); });
    if (!error_.empty()) throw base::InputError(error_);
    queue_.push_back({std::move(topic), time_ns, {&type, std::move(bytes)}});
    // The worker takes the whole queue at once: it waits only when it has emptied it.
    if (queue_.size() == 1) not_empty_.notify_one();
  }

  // Waits for every message to be written, then writes the index; throws base::InputError.
  void close() {
    stop();
    if (!error_.empty()) throw base::InputError(error_);
    try {
      close_bag(*bag_);
    } catch (const rosbag::BagException& e) {
      throw base::InputError(path_ + ": " + e.what());
    }
  }

 private:
  struct Queued {
    std::string topic;
    std::int64_t time_ns = 0;
    internal::SerializedMessage message;
  };
  static constexpr std::size_t kQueued = 1024;  // a few MB of scans at most

  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    not_empty_.notify_one();
    if (worker_.joinable()) worker_.join();
  }

  void drain() {
    std::deque<Queued> batch;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        not_empty_.wait(lock, [this] { return !queue_.empty() || done_; });
        if (queue_.empty()) return;
        batch.swap(queue_);
      }
      not_full_.notify_one();
      for (const Queued& q : batch) {
        try {
          bag_->write(q.topic, bag_time(q.time_ns), q.message);
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(mutex_);
          error_ = path_ + ": " + q.topic + ": " + e.what();
          queue_.clear();
          not_full_.notify_all();
          return;
        }
      }
      batch.clear();
    }
  }

  std::string path_;
  BagPtr bag_;
  std::thread worker_;
  std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
  std::deque<Queued> queue_;
  bool done_ = false;
  std::string error_;  // the first write error, for the next write or close
};

struct TelemetryBagWriter::Impl {
  std::optional<BagFile> file;
  std::vector<Wheel> wheels;
  std::optional<Eigen::Isometry3d> X_odom_base;  // the latest odometry/filtered pose
  std::string odom_frame;
  std::int64_t next_clock_ns = 0;
  std::uint32_t joint_state_seq = 0;
  std::map<std::string, std::uint64_t> counts;

  template <class M>
  void write(const std::string& topic, std::int64_t time_ns, const M& message) {
    file->write(topic, time_ns, ros1_type<M>(), internal::ros1_serialize(message));
    ++counts[topic];
  }

  void write_tf(std::int64_t time_ns, const Header& header, const std::string& child,
                const Eigen::Isometry3d& X) {
    TFMessage tf;
    tf.transforms.push_back(stamped(header.stamp_ns, header.frame_id, child, X));
    write(kBagTf, time_ns, tf);
  }

  void write_joints(std::int64_t time_ns, const Feedback& feedback) {
    JointState joints;
    joints.header.seq = joint_state_seq++;
    joints.header.stamp_ns = feedback.header.stamp_ns;
    TFMessage tf;
    for (const Wheel& w : wheels) {
      const DriveFeedback& d = feedback.drivers[w.side];
      joints.name.push_back(w.joint.name);
      joints.position.push_back(d.measured_travel);
      joints.velocity.push_back(d.measured_velocity);
      const Eigen::Isometry3d X = w.joint.X_PJ * Eigen::AngleAxisd(d.measured_travel, w.joint.axis);
      tf.transforms.push_back(
          stamped(feedback.header.stamp_ns, w.joint.parent_link, w.joint.child_link, X));
    }
    write(kBagJointStates, time_ns, joints);
    write(kBagTf, time_ns, tf);
  }

  void derive(const TopicMessage& msg) {
    if (msg.topic == topics::kOdometryFiltered) {
      const auto& odom = std::get<Odometry>(msg.message);
      X_odom_base = isometry(odom.pose.pose.position, odom.pose.pose.orientation);
      odom_frame = odom.header.frame_id;
      write_tf(msg.time_ns, odom.header, odom.child_frame_id, *X_odom_base);
    } else if (msg.topic == topics::kAmclPose && X_odom_base) {
      const auto& amcl = std::get<PoseWithCovarianceStamped>(msg.message);
      const Eigen::Isometry3d X_map_base =
          isometry(amcl.pose.pose.position, amcl.pose.pose.orientation);
      write_tf(msg.time_ns, amcl.header, odom_frame, X_map_base * X_odom_base->inverse());
    } else if (msg.topic == topics::kFeedback && !wheels.empty()) {
      write_joints(msg.time_ns, std::get<Feedback>(msg.message));
    }
  }
};

TelemetryBagWriter::TelemetryBagWriter(const std::string& path, const RobotModel& robot)
    : impl_(std::make_unique<Impl>()) {
  impl_->file.emplace(path);
  TFMessage fixed;
  for (const Joint& j : robot.joints()) {
    if (j.type == Joint::Type::kFixed) {
      fixed.transforms.push_back(stamped(0, j.parent_link, j.child_link, j.X_PJ));
    } else if (j.type == Joint::Type::kContinuous) {
      impl_->wheels.push_back({j, j.X_PJ.translation().y() > 0.0 ? 0U : 1U});
    }
  }
  impl_->write(kBagTfStatic, 0, fixed);
}

TelemetryBagWriter::~TelemetryBagWriter() = default;

void TelemetryBagWriter::record(const TopicMessage& msg) {
  FB_CHECK(impl_->file);  // not after close()
  for (; impl_->next_clock_ns <= msg.time_ns; impl_->next_clock_ns += kBagClockPeriodNs)
    impl_->write(kBagClock, impl_->next_clock_ns, Clock{impl_->next_clock_ns});
  std::visit([&](const auto& m) { impl_->write("/" + msg.topic, msg.time_ns, m); }, msg.message);
  impl_->derive(msg);
}

void TelemetryBagWriter::close() {
  if (!impl_->file) return;
  struct Reset {
    std::optional<BagFile>& file;
    ~Reset() { file.reset(); }
  } reset{impl_->file};
  impl_->file->close();
}

const std::map<std::string, std::uint64_t>& TelemetryBagWriter::message_counts() const {
  return impl_->counts;
}

TopicRemap parse_topic_remaps(const std::vector<std::string>& values) {
  TopicRemap out;
  for (const std::string& v : values) {
    const auto at = v.find(":=");
    const std::string from = strip_slash(v.substr(0, at));
    const std::string to = at == std::string::npos ? "" : strip_slash(v.substr(at + 2));
    if (at == std::string::npos || from.empty() || to.empty())
      throw base::InputError("--remap " + v +
                             ": not FROM:=TO (for example /odometry/filtered:=/odom)");
    if (!topic_prototype(from))
      throw base::InputError("--remap " + v + ": " + from + " is not a topic faultbench reads");
    if (!out.emplace(from, to).second)
      throw base::InputError("--remap " + v + ": " + from + " is remapped twice");
  }
  return out;
}

namespace {

// Every message of a bag read as rosbag_storage reads it; what went wrong, or empty.
std::string read_every_message(const std::string& path) {
  try {
    rosbag::Bag bag;
    bag.open(path, rosbag::bagmode::Read);
    rosbag::View view(bag);
    std::vector<std::uint8_t> buffer;
    for (const rosbag::MessageInstance& m : view) {
      buffer.resize(m.size());
      ros::serialization::OStream stream(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
      m.write(stream);
    }
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace

void check_bag_in_child_process(const std::string& path, std::chrono::milliseconds deadline) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw base::InputError(path + ": cannot check the bag (no pipe)");
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    throw base::InputError(path + ": cannot check the bag (no process)");
  }
  if (pid == 0) {
    ::close(pipe_fds[0]);
    const std::string problem = read_every_message(path);
    if (!problem.empty() && ::write(pipe_fds[1], problem.data(), problem.size()) < 0) _exit(3);
    _exit(problem.empty() ? 0 : 2);
  }
  ::close(pipe_fds[1]);
  int status = 0;
  const auto end = std::chrono::steady_clock::now() + deadline;
  bool done = false;
  while (!done) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) {
      done = true;
    } else if (std::chrono::steady_clock::now() >= end) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ::close(pipe_fds[0]);
      throw base::InputError(path + ": a corrupt bag: reading it did not end within " +
                             std::to_string(deadline.count() / 1000) + " s");
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  std::string problem;
  char chunk[512];
  for (ssize_t n; (n = ::read(pipe_fds[0], chunk, sizeof chunk)) > 0;) problem.append(chunk, n);
  ::close(pipe_fds[0]);
  // Exit 2 is rosbag_storage's own error; a signal, or another status (a sanitizer's report of
  // the fault ends the child with 1), is a crash.
  if (WIFEXITED(status) && WEXITSTATUS(status) == 2) {
    throw base::InputError(path + ": not a readable ROS 1 bag: " + problem);
  }
  if (WIFSIGNALED(status)) {
    throw base::InputError(path + ": a corrupt bag: reading it crashed rosbag_storage (signal " +
                           std::to_string(WTERMSIG(status)) + ")");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw base::InputError(path + ": a corrupt bag: reading it crashed rosbag_storage (exit " +
                           "status " + std::to_string(WEXITSTATUS(status)) + ")");
  }
}

std::chrono::milliseconds bag_check_deadline(const std::string& path) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  // rosbag_storage reads hundreds of MB a second here: 10 MB a second is a hang.
  return std::chrono::milliseconds(10'000 + (ec ? 0 : bytes / 10'000));
}

struct TelemetryBagReader::Impl {
  std::string path;
  BagPtr bag;
  std::optional<rosbag::View> view;
  rosbag::View::iterator it;
  std::map<std::string, std::string> bench_topic;  // bag topic -> telemetry topic, read
  std::vector<std::string> topics;                 // every telemetry topic the bag holds
  std::vector<std::string> notes;
  std::vector<std::uint8_t> buffer;
  std::deque<TopicMessage> pending;  // the messages of one time, in known_topics() order

  TopicMessage read(const rosbag::MessageInstance& m);
};

TopicMessage TelemetryBagReader::Impl::read(const rosbag::MessageInstance& m) {
  TopicMessage out;
  out.topic = bench_topic.at(m.getTopic());
  out.time_ns = static_cast<std::int64_t>(m.getTime().toNSec());
  const std::string where =
      path + ": " + m.getTopic() + " at " + std::to_string(out.time_ns) + " ns";
  try {
    buffer.resize(m.size());
    ros::serialization::OStream stream(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
    m.write(stream);
  } catch (const std::exception& e) {
    throw base::InputError(where + ": " + e.what());
  }
  const std::string_view bytes(reinterpret_cast<const char*>(buffer.data()), buffer.size());
  out.message = *topic_prototype(out.topic);
  std::visit(
      [&](auto& msg) {
        msg = internal::ros1_deserialize<std::decay_t<decltype(msg)>>(bytes, where);
      },
      out.message);
  return out;
}

TelemetryBagReader::TelemetryBagReader(const std::string& path, const std::set<std::string>& wanted,
                                       const TopicRemap& remap)
    : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.path = path;
  check_bag_in_child_process(path, bag_check_deadline(path));
  std::map<std::string, std::string> from_recorded;  // recorded name -> telemetry topic
  for (const auto& [topic, recorded] : remap) from_recorded[recorded] = topic;
  try {
    r.bag = open_bag(path, rosbag::bagmode::Read);
    rosbag::View all(*r.bag);
    std::vector<std::string> skipped;
    std::vector<std::string> read;
    std::set<std::string> seen;
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      if (!seen.insert(c->topic).second) continue;
      const std::string recorded = strip_slash(c->topic);
      std::string topic = recorded;
      if (const auto f = from_recorded.find(recorded); f != from_recorded.end()) {
        topic = f->second;
      } else if (remap.count(recorded)) {
        skipped.push_back(c->topic + " (remapped away)");
        continue;
      }
      const std::optional<AnyMessage> prototype = topic_prototype(topic);
      if (!prototype) {
        skipped.push_back(c->topic);
        continue;
      }
      const Ros1Type& type = ros1_type_of(*prototype);
      if (c->datatype != type.datatype || c->md5sum != type.md5sum) {
        throw base::InputError(path + ": " + c->topic + " is " + c->datatype + " (md5sum " +
                               c->md5sum + "); faultbench reads " + topic + " as " + type.datatype +
                               " (md5sum " + type.md5sum + ")");
      }
      r.topics.push_back(topic);
      if (wanted.empty() || wanted.count(topic)) {
        r.bench_topic[c->topic] = topic;
        read.push_back(c->topic);
      }
    }
    std::sort(r.topics.begin(), r.topics.end());
    std::sort(skipped.begin(), skipped.end());
    if (!skipped.empty()) {
      std::string list;
      for (const std::string& s : skipped) list += (list.empty() ? "" : ", ") + s;
      r.notes.push_back(list + ": not telemetry faultbench reads, skipped");
    }
    r.view.emplace(*r.bag, rosbag::TopicQuery(read));
    r.it = r.view->begin();
  } catch (const rosbag::BagException& e) {
    throw base::InputError(path + ": not a readable ROS 1 bag: " + e.what());
  }
}

TelemetryBagReader::~TelemetryBagReader() = default;

std::optional<TopicMessage> TelemetryBagReader::next() {
  Impl& r = *impl_;
  if (r.pending.empty()) {
    // A bag orders equal times by its own index; the CSV reader's tie order makes a bag replay
    // exactly as its CSV directory does.
    for (; r.it != r.view->end(); ++r.it) {
      if (!r.pending.empty() &&
          r.it->getTime().toNSec() != static_cast<std::uint64_t>(r.pending.front().time_ns))
        break;
      r.pending.push_back(r.read(*r.it));
    }
    std::stable_sort(r.pending.begin(), r.pending.end(),
                     [](const TopicMessage& a, const TopicMessage& b) {
                       return topic_rank(a.topic) < topic_rank(b.topic);
                     });
  }
  if (r.pending.empty()) return std::nullopt;
  TopicMessage out = std::move(r.pending.front());
  r.pending.pop_front();
  return out;
}

std::vector<std::string> TelemetryBagReader::topics() const { return impl_->topics; }

const std::vector<std::string>& TelemetryBagReader::notes() const { return impl_->notes; }

bool is_ros1_bag(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[13] = {};
  in.read(magic, 13);
  return in.gcount() == 13 && std::string_view(magic, 13) == "#ROSBAG V2.0\n";
}

}  // namespace faultbench::robots
