#!/usr/bin/env python3
"""Closed loop over ROS1: roscore on 127.0.0.1 and a free port, the fake drone (the simulator behind topics) and
omnitopo_node on sim time, exploring a world to the end. Checks that the run finished, covered the world and never
collided; prints the node's latency, message counts, setpoint rate, CPU share and peak RSS, and (with --cli) the
coverage of the in-process run on the same world and seed. Every process it starts is stopped by its PID."""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

from ros_session import Session, proc_figures


def add_run_args(ap):
    ap.add_argument("--node", required=True)
    ap.add_argument("--drone", required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--rate-factor", type=float, default=4.0, help="sim seconds per wall second")
    ap.add_argument("--tracking-lag", type=float, default=0.05)
    # On sim time a timeout is in sim seconds: at rate factor 4, 0.5 s is 125 ms of a busy 2-core machine's wall
    # clock (the node's defaults, 0.1 and 1 s, are for a real drone's wall clock).
    ap.add_argument("--odometry-timeout", type=float, default=0.5)
    ap.add_argument("--cloud-timeout", type=float, default=2.0)
    ap.add_argument("--config", default="", help="run config YAML for both sides")


def fly(session, args, name, max_sim_time, drone_params=None, node_params=None):
    """One flight: fake_drone and omnitopo_node until the drone ends. Returns the drone's result (with the node's
    last status), the node's CPU seconds and peak RSS, and the node's log."""
    result = os.path.join(session.work, name + ".json")
    session.clear_params("/fake_drone/")
    session.clear_params("/omnitopo_node/")
    session.set_params("/fake_drone/", {"world": args.world, "seed": args.seed, "rate_factor": args.rate_factor,
                                        "tracking_lag_s": args.tracking_lag, "max_sim_time_s": max_sim_time,
                                        "result": result, "config": args.config, **(drone_params or {})})
    drone = session.start(name + "_drone", [args.drone])
    # The node flies the world's bounds (as the in-process run does); the drone has loaded the world and says them.
    bounds = session.wait_params(["/fake_drone/world_bounds_min", "/fake_drone/world_bounds_max"], drone)
    session.set_params("/omnitopo_node/", {"autostart": True, "seed": args.seed, "bounds_min": bounds[0],
                                           "bounds_max": bounds[1], "planner_config": args.config,
                                           "odometry_timeout_s": args.odometry_timeout,
                                           "cloud_timeout_s": args.cloud_timeout, **(node_params or {})})
    node = session.start(name + "_node", [args.node])
    timeout = max_sim_time / args.rate_factor + 120
    try:
        drone.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        raise RuntimeError(f"the fake drone did not end within {timeout:.0f} s")
    cpu, rss = proc_figures(node.pid) if node.poll() is None else (float("nan"), float("nan"))
    session.stop_all(keep_roscore=True)
    with open(result) as f:
        r = json.load(f)
    return r, cpu, rss, session.log(name + "_node")


def main():
    ap = argparse.ArgumentParser()
    add_run_args(ap)
    ap.add_argument("--max-sim-time", type=float, default=900.0)
    ap.add_argument("--min-coverage", type=float, default=0.95)
    ap.add_argument("--cli", help="omnitopo, to run the same world and seed in process and compare coverage")
    args = ap.parse_args()

    session = Session(tempfile.mkdtemp(prefix="omnitopo_closed_loop_"))
    failures = []
    try:
        session.start_roscore()
        session.master.setParam("/test", "/use_sim_time", True)
        r, cpu, rss, node_log = fly(session, args, "explore", args.max_sim_time,
                                    node_params={"unknown_for_test": 1})
        st = r.get("node_status") or {}
        wall = r["wall_s"]
        lat = st.get("latency_ms", {})
        clouds = st.get("clouds", {})
        gap = r.get("setpoint_gap_ms", {})
        print(json.dumps(r, indent=1))
        print(f"closed_loop: end {r['end']}, finished {r['finished']}, coverage {100 * r['coverage']:.2f} %, "
              f"collisions {r['collisions']}, sim time {r['sim_time_s']:.1f} s in {wall:.1f} s wall "
              f"(rate factor {args.rate_factor})")
        print(f"closed_loop: cloud-to-setpoint latency median {lat.get('median', float('nan')):.3f} ms, "
              f"p99 {lat.get('p99', float('nan')):.3f} ms, max {lat.get('max', float('nan')):.3f} ms "
              f"over {lat.get('n', 0)} frames")
        print(f"closed_loop: clouds published {r['clouds_published']}, received {clouds.get('received')}, "
              f"paired {clouds.get('paired')}, planned {st.get('planned')}, dropped {clouds.get('dropped')}, "
              f"seq gaps {clouds.get('seq_gaps')}, refused {clouds.get('refused')}")
        print(f"closed_loop: setpoints {r['setpoints_received']} received at {r.get('setpoint_rate_hz', 0):.1f} Hz "
              f"of sim time (gap median {gap.get('median', 0):.1f} ms, p99 {gap.get('p99', 0):.1f} ms, "
              f"max {gap.get('max', 0):.1f} ms)")
        print(f"closed_loop: node CPU {cpu:.1f} s over {wall:.1f} s wall = {100 * cpu / wall:.1f} % of one core, "
              f"peak RSS {rss:.1f} MB")
        warned = "unknown parameter ~unknown_for_test" in node_log
        print(f"closed_loop: node warned about the unknown parameter by name: {warned}")
        if not r["finished"]:
            failures.append(f"not finished (end: {r['end']})")
        if r["collisions"] != 0:
            failures.append(f"{r['collisions']} collision(s)")
        if r["coverage"] < args.min_coverage:
            failures.append(f"coverage {r['coverage']:.4f} < {args.min_coverage}")
        if not warned:
            failures.append("no warning for the unknown parameter ~unknown_for_test")
        if args.cli:
            out = os.path.join(session.work, "in_process")
            cmd = [args.cli, "explore", "--world", args.world, "--seed", str(args.seed), "--out", out]
            if args.config:
                cmd += ["--config", args.config]
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=session.env)
            with open(os.path.join(out, "report.json")) as f:
                ip = json.load(f)
            diff = 100 * (r["coverage"] - ip["coverage"])
            print(f"closed_loop: in-process coverage {100 * ip['coverage']:.2f} % in {ip['sim_time_s']:.1f} s sim; "
                  f"closed loop - in process = {diff:+.2f} points")
            if abs(diff) > 1.0:
                failures.append(f"coverage {diff:+.2f} points from the in-process run (limit 1)")
    except Exception as e:  # noqa: BLE001 (any failure is reported with the logs)
        failures.append(f"{type(e).__name__}: {e}")
    finally:
        session.stop_all()
    for f in failures:
        print("closed_loop: FAILED: " + f)
    if failures:
        session.tails()
        print(f"closed_loop: logs and results are kept in {session.work}")
    else:
        shutil.rmtree(session.work)
    print("closed_loop: 1 passed, 0 failed" if not failures else "closed_loop: 0 passed, 1 failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
