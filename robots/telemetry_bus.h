#pragma once
// The in-process telemetry bus: publishers hand it messages, subscribers get them in the order
// they subscribed, synchronously. Deterministic by construction (no threads, no clocks).

#include <functional>
#include <string>
#include <vector>

#include "robots/messages.h"

namespace faultbench::robots {

class TelemetryBus {
 public:
  using Handler = std::function<void(const TopicMessage&)>;

  // Delivers messages of one topic to handler.
  void subscribe(const std::string& topic, Handler handler);
  // Delivers every message (recorders, monitors).
  void subscribe_all(Handler handler);
  // Delivers msg to the subscribers of its topic, then to the catch-all subscribers.
  void publish(const TopicMessage& msg) const;

 private:
  struct Subscription {
    std::string topic;  // empty: every topic
    Handler handler;
  };
  std::vector<Subscription> subscriptions_;
};

}  // namespace faultbench::robots
