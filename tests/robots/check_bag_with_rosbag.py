#!/usr/bin/python3
"""Reads a run's run.bag with Debian's python3-rosbag, a reader that is not faultbench's, and checks
it against the run's CSVs:

- every CSV topic is in the bag, under /TOPIC, with as many messages as the CSV has rows, and each
  message's fields (flattened as `rostopic echo -p` names them) equal the row's cells: times as
  nanoseconds, float32 fields as the CSV's value rounded to float32, NaN equal to NaN;
- rosbag finds the MD5 sum the bag records equal to the one it computes from the recorded
  definition (it warns on stderr otherwise, and this script fails on that warning);
- the derived topics count as the bag writer promises: one /joint_states and one wheel /tf per
  feedback, one /tf per odometry/filtered and per amcl_pose (after the first EKF pose), one
  /tf_static, a /clock every 10 ms up to the last message;
- map -> odom composed with odom -> base_link is the localiser's pose;
- with --diagnosers, /diagnostics holds the diagnosers' arrays (statuses named faultbench/...)
  beside the robot's own (jackal_node: ...).

Usage: check_bag_with_rosbag.py RUN_DIR [--diagnosers]. Prints one line per topic; exits 1 on the
first mismatch.
"""

import contextlib
import csv
import io
import math
import os
import struct
import sys

import rosbag
import genpy


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def flatten(msg, prefix, out):
    """A message's fields as rostopic echo -p names them: field.a.b, arrays as name0, name1."""
    for name, slot_type in zip(msg.__slots__, msg._slot_types):
        value = getattr(msg, name)
        path = prefix + name
        base = slot_type.split("[")[0]
        if isinstance(value, (genpy.Time, genpy.Duration)):
            out[path] = ("time", value.to_nsec())
        elif isinstance(value, genpy.Message):
            flatten(value, path + ".", out)
        elif "[" in slot_type:
            if base == "uint8" and isinstance(value, bytes):
                value = list(value)
            for i, element in enumerate(value):
                if isinstance(element, genpy.Message):
                    flatten(element, path + str(i) + ".", out)
                else:
                    out[path + str(i)] = (base, element)
        else:
            out[path] = (base, value)


def equal(kind, value, cell):
    if kind == "string":
        return value == cell
    if kind == "bool":
        return cell == str(bool(value))
    if kind == "time" or kind.startswith("int") or kind.startswith("uint"):
        return int(cell) == int(value)
    number = float(cell)
    if kind == "float32":
        number = struct.unpack("<f", struct.pack("<f", number))[0]
    if math.isnan(number) and math.isnan(value):
        return True
    return number == value


def csv_topic(filename):
    return filename[: -len(".csv")].replace("-", "/")


def check_diagnostics(bag):
    robot = diagnosers = 0
    for _, msg, _ in bag.read_messages(topics=["/diagnostics"]):
        names = [s.name for s in msg.status]
        if names and all(n.startswith("faultbench/") for n in names):
            diagnosers += 1
        elif any(n.startswith("jackal_node: ") for n in names):
            robot += 1
    if robot == 0 or diagnosers == 0:
        fail("/diagnostics: %d arrays of the robot's, %d of the diagnosers'" % (robot, diagnosers))
    print("%-40s %6d of the robot's, %d of the diagnosers'" % ("/diagnostics", robot, diagnosers))


def main(run_dir, diagnosers):
    warnings = io.StringIO()
    with contextlib.redirect_stderr(warnings):
        bag = rosbag.Bag(os.path.join(run_dir, "run.bag"))
        info = bag.get_type_and_topic_info().topics
        counts = {topic: t.message_count for topic, t in info.items()}
        rows = {}
        for filename in sorted(os.listdir(run_dir)):
            if not filename.endswith(".csv"):
                continue
            topic = csv_topic(filename)
            with open(os.path.join(run_dir, filename), newline="") as f:
                reader = csv.reader(f)
                header = next(reader)
                table = list(reader)
            rows[topic] = len(table)
            bag_topic = "/" + topic
            if counts.get(bag_topic) != len(table):
                fail("%s: %s rows in the CSV, %s messages in the bag"
                     % (topic, len(table), counts.get(bag_topic)))
            for i, (_, msg, t) in enumerate(bag.read_messages(topics=[bag_topic])):
                row = table[i]
                if max(int(row[0]), 1) != t.to_nsec():
                    fail("%s #%d: %%time %s, bag time %d" % (topic, i, row[0], t.to_nsec()))
                fields = {}
                flatten(msg, "field.", fields)
                for column, cell in zip(header[1:], row[1:]):
                    if column not in fields:
                        if cell != "":
                            fail("%s #%d: %s is %r in the CSV, absent in the bag"
                                 % (topic, i, column, cell))
                        continue
                    kind, value = fields.pop(column)
                    if not equal(kind, value, cell):
                        fail("%s #%d: %s is %r in the CSV, %r in the bag"
                             % (topic, i, column, cell, value))
                if fields:
                    fail("%s #%d: fields not in the CSV: %s" % (topic, i, sorted(fields)))
            print("%-40s %6d messages equal to the CSV (%s)" % (bag_topic, len(table),
                                                              info[bag_topic].msg_type))
        check_derived(bag, counts, rows)
        if diagnosers:
            check_diagnostics(bag)
    if "WARNING" in warnings.getvalue() or "md5sum" in warnings.getvalue():
        fail("rosbag warned: " + warnings.getvalue())


def check_derived(bag, counts, rows):
    feedback = rows.get("feedback", 0)
    if counts.get("/joint_states") != feedback:
        fail("/joint_states: %s messages for %d feedback rows" % (counts.get("/joint_states"),
                                                                   feedback))
    if counts.get("/tf_static") != 1:
        fail("/tf_static: %s messages" % counts.get("/tf_static"))
    ekf = [(t.to_nsec(), m.pose.pose) for _, m, t in bag.read_messages(topics=["/odometry/filtered"])]
    amcl = {m.header.stamp.to_nsec(): m.pose.pose
            for _, m, _ in bag.read_messages(topics=["/amcl_pose"])}
    odom = map_odom = 0
    for _, msg, t in bag.read_messages(topics=["/tf"]):
        for tf in msg.transforms:
            if tf.header.frame_id == "odom" and tf.child_frame_id == "base_link":
                odom += 1
            elif tf.header.frame_id == "map" and tf.child_frame_id == "odom":
                map_odom += 1
                # The writer took the latest EKF pose it had been given; one published at the
                # same time as the localiser's may have come just before or just after it.
                now = t.to_nsec()
                before = [p for when, p in ekf if when <= now][-2:]
                if not any(composes(tf.transform, p, amcl[tf.header.stamp.to_nsec()])
                           for p in before):
                    fail("/tf at %d ns: map -> odom * odom -> base_link is not the localiser's "
                         "pose" % now)
    if odom != rows.get("odometry/filtered"):
        fail("/tf: %d odom -> base_link for %s EKF poses" % (odom, rows.get("odometry/filtered")))
    wheel_tfs = counts["/tf"] - odom - map_odom
    if wheel_tfs != feedback:
        fail("/tf: %d wheel transforms for %d feedback rows" % (wheel_tfs, feedback))
    last = bag.get_end_time()
    last = int(round(last * 1e9))
    if counts.get("/clock") != last // 10_000_000 + 1:
        fail("/clock: %s messages up to %d ns" % (counts.get("/clock"), last))
    print("%-40s %6d (one per feedback)" % ("/joint_states", feedback))
    if map_odom == 0:
        fail("/tf: no map -> odom")
    print("%-40s %6d odom->base_link, %d map->odom (each composing to the localiser's pose), "
          "%d wheel sets" % ("/tf", odom, map_odom, wheel_tfs))
    print("%-40s %6d (every 10 ms)" % ("/clock", counts["/clock"]))


def yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def composes(map_odom, ekf, amcl):
    """Whether map -> odom applied to the EKF's pose (planar) gives the localiser's pose."""
    a = yaw(map_odom.rotation)
    x = map_odom.translation.x + math.cos(a) * ekf.position.x - math.sin(a) * ekf.position.y
    y = map_odom.translation.y + math.sin(a) * ekf.position.x + math.cos(a) * ekf.position.y
    heading = math.remainder(a + yaw(ekf.orientation) - yaw(amcl.orientation), math.tau)
    return abs(x - amcl.position.x) < 1e-9 and abs(y - amcl.position.y) < 1e-9 and \
        abs(heading) < 1e-9


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3) or sys.argv[2:] not in ([], ["--diagnosers"]):
        sys.exit("usage: check_bag_with_rosbag.py RUN_DIR [--diagnosers]")
    main(sys.argv[1], len(sys.argv) == 3)
