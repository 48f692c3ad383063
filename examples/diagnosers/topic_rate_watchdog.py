#!/usr/bin/env python3
"""A topic-rate watchdog as an external faultbench diagnoser (standard library only).

faultbench writes the telemetry to stdin as JSON lines, and after each tick's messages a line
{"tick": T}; the diagnoser answers each tick with one JSON line on stdout. This one says the
lidar is lost when the scan falls silent for half a second or under a fifth of its beams read
a range, and the IMU is lost when imu/data falls silent for half a second.

    faultbench run scenarios/lidarIntercept_jackal.yaml \\
        --diagnoser-cmd "python3 examples/diagnosers/topic_rate_watchdog.py"
"""
import json
import math
import sys

SILENT_S = 0.5          # a topic this long without a message is lost
MIN_VALID_SHARE = 0.2   # a scan with fewer valid ranges is a lost lidar


def valid_share(fields):
    """The share of a LaserScan's ranges that read a finite range."""
    ranges = [v for k, v in fields.items() if k.startswith("ranges")]
    if not ranges:
        return 0.0
    finite = [r for r in ranges if isinstance(r, (int, float)) and math.isfinite(r)]
    return len(finite) / len(ranges)


def diagnose(now, last_seen, scan_share):
    """The class, component and action for the tick at `now` (s)."""
    def silent(topic):
        return topic in last_seen and now - last_seen[topic] > SILENT_S
    if silent("scan") or scan_share < MIN_VALID_SHARE:
        return "AbNormalLidarIntercept", "lidar", "change_plan"
    if silent("imu/data"):
        return "AbNormalImuIntercept", "imu", "change_plan"
    return "Normal", "", "continue"


def main():
    last_seen = {}
    scan_share = 1.0
    for line in sys.stdin:
        message = json.loads(line)
        if "tick" in message:
            now = message["tick"]
            fault, component, action = diagnose(now, last_seen, scan_share)
            print(json.dumps({"time": now, "class": fault, "component": component,
                              "action": action}), flush=True)
            continue
        last_seen[message["topic"]] = message["stamp"]
        if message["topic"] == "scan":
            scan_share = valid_share(message["fields"])


if __name__ == "__main__":
    main()
