#include "robots/telemetry_bus.h"

namespace faultbench::robots {

void TelemetryBus::subscribe(const std::string& topic, Handler handler) {
  subscriptions_.push_back({topic, std::move(handler)});
}

void TelemetryBus::subscribe_all(Handler handler) {
  subscriptions_.push_back({std::string(), std::move(handler)});
}

void TelemetryBus::publish(const TopicMessage& msg) const {
  for (const Subscription& s : subscriptions_) {
    if (!s.topic.empty() && s.topic == msg.topic) s.handler(msg);
  }
  for (const Subscription& s : subscriptions_) {
    if (s.topic.empty()) s.handler(msg);
  }
}

}  // namespace faultbench::robots
