#!/usr/bin/env python3
"""Export and replay: `omnitopo explore --bag` writes a simulated run as a bag, which Debian's Python rosbag reads
without the project's message code (types decoded from the definitions the bag carries, as rviz and Foxglove
decode them); `omnitopo replay` of that bag, run twice, writes the same report both times, and the planner it
runs sees the frames the simulated run's planner saw, so its graph and iteration count are the simulated run's."""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

import rosbag  # Debian's python3-rosbag: run this with /usr/bin/python3 (the first python3 on PATH may lack it)

MD5 = {"quadrotor_msgs/PositionCommand": "4712f0609ca29a79af79a35ca3e3967a",
       "mavros_msgs/PositionTarget": "dedb0081aaf8cb20209737746bb49117"}
TOPICS = {"/odom": "nav_msgs/Odometry", "/tf": "tf2_msgs/TFMessage", "/cloud": "sensor_msgs/PointCloud2",
          "/omnitopo/position_cmd": "quadrotor_msgs/PositionCommand",
          "/omnitopo/setpoint_raw": "mavros_msgs/PositionTarget", "/omnitopo/trajectory": "nav_msgs/Path",
          "/omnitopo/markers": "visualization_msgs/MarkerArray"}


def without_timings(report):
    """The report less what is measured on the wall clock (and the input's own name)."""
    r = dict(report)
    for key in ("timing_ms", "replay"):
        r.pop(key, None)
    return r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--max-sim-time", type=float, default=60.0)
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="omnitopo_bag_")
    bag_path = os.path.join(work, "run.bag")
    failures = []

    def check(ok, what):
        print(("ok: " if ok else "FAILED: ") + what, flush=True)
        if not ok:
            failures.append(what)

    explore_out = os.path.join(work, "explore")
    subprocess.run([args.cli, "explore", "--world", args.world, "--seed", str(args.seed), "--out", explore_out,
                    "--max-sim-time", str(args.max_sim_time), "--bag", bag_path], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(explore_out, "report.json")) as f:
        explored = json.load(f)

    # The bag as a tool without the project reads it.
    with rosbag.Bag(bag_path) as bag:
        info = bag.get_type_and_topic_info()
        for topic, msg_type in TOPICS.items():
            t = info.topics.get(topic)
            check(t is not None and t.msg_type == msg_type, f"{topic} holds {msg_type}")
        for conn in bag._connections.values():
            if conn.datatype in MD5:
                check(conn.md5sum == MD5[conn.datatype], f"{conn.topic}: md5sum {conn.md5sum} is upstream's")
            check(len(conn.msg_def) > 0, f"{conn.topic}: the bag carries the definition of {conn.datatype}")
        clouds = info.topics["/cloud"].message_count
        check(clouds == explored["iterations"], f"one cloud per iteration ({clouds} vs {explored['iterations']})")
        stamps = [m.header.stamp.to_sec() for _, m, _ in bag.read_messages(topics=["/omnitopo/position_cmd"])]
        gaps = sorted(b - a for a, b in zip(stamps, stamps[1:]))
        rate = (len(stamps) - 1) / (stamps[-1] - stamps[0])
        print(f"bag: {clouds} clouds, {len(stamps)} setpoints at {rate:.2f} Hz (largest gap {1e3 * gaps[-1]:.1f} ms)")
        check(abs(gaps[-1] - 0.02) < 1e-6 and abs(gaps[0] - 0.02) < 1e-6, "setpoints every 20 ms (50 Hz)")
        _, cmd, _ = next(bag.read_messages(topics=["/omnitopo/position_cmd"]))
        _, odom, _ = next(bag.read_messages(topics=["/odom"]))
        check(abs(cmd.position.x - odom.pose.pose.position.x) < 1e-9, "the first setpoint is where the run started")

    replays = []
    for k in range(2):
        out = os.path.join(work, f"replay{k}")
        subprocess.run([args.cli, "replay", bag_path, "--world", args.world, "--seed", str(args.seed), "--out", out],
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "report.json")) as f:
            replays.append(json.load(f))
    a, b = replays
    check(without_timings(a) == without_timings(b), "two replays of the bag write the same report")
    rp = a["replay"]
    check(rp["clouds"] == clouds and rp["paired"] == clouds and rp["refused"] == 0,
          f"every cloud paired ({rp['paired']} of {rp['clouds']}, {rp['refused']} refused)")
    check(a["iterations"] == explored["iterations"], f"replay iterations {a['iterations']} = {explored['iterations']}")
    differ = {k: (a["graph"].get(k), v) for k, v in explored["graph"].items() if a["graph"].get(k) != v}
    check(not differ, f"the replay's graph figures are the run's (differing, replay vs run: {differ})")
    check(a["finished"] == explored["finished"], f"replay finished {a['finished']} as the run did")
    print(f"replay: coverage {100 * a['coverage']:.2f} % from the recorded poses, the run's "
          f"{100 * explored['coverage']:.2f} %")
    check(abs(a["coverage"] - explored["coverage"]) < 0.01, "replay coverage within 1 point of the run's")
    for name in ("report.json", "progress.csv", "coverage.png", "map.png"):
        check(os.path.exists(os.path.join(work, "replay0", name)), f"replay wrote {name}")
    if failures:
        print(f"bag_round_trip: the bag and the reports are kept in {work}")
    else:
        shutil.rmtree(work)
    print("bag_round_trip: 1 passed, 0 failed" if not failures else "bag_round_trip: 0 passed, 1 failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
