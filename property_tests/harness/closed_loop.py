#!/usr/bin/env python3
"""Closed loop over ROS1: roscore on 127.0.0.1 and a free port, the fake drone (the simulator behind topics) and
omnitopo_node on sim time, exploring a world to the end. Checks that the run finished, covered the world and never
collided; prints the node's latency, message counts, CPU share and peak RSS, and (with --cli) the coverage of the
in-process run on the same world and seed. Every process it starts is stopped by its PID (SIGINT, then SIGKILL)."""
import argparse
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import xmlrpc.client


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def stop(proc, name):
    if proc.poll() is not None:
        return
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        print(f"closed_loop: {name} (pid {proc.pid}) ignored SIGINT; killing it", flush=True)
        proc.kill()
        proc.wait()


def proc_figures(pid):
    """CPU seconds (user + system) and peak RSS (MB) of a live process, from /proc."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    ticks = os.sysconf("SC_CLK_TCK")
    cpu = (int(fields[11]) + int(fields[12])) / ticks
    rss = 0.0
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                rss = int(line.split()[1]) / 1024.0
    return cpu, rss


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--node", required=True)
    ap.add_argument("--drone", required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--rate-factor", type=float, default=4.0, help="sim seconds per wall second")
    ap.add_argument("--tracking-lag", type=float, default=0.05)
    ap.add_argument("--max-sim-time", type=float, default=900.0)
    ap.add_argument("--min-coverage", type=float, default=0.95)
    ap.add_argument("--expect-finished", type=int, default=1)
    # On sim time a timeout is in sim seconds: at rate factor 4, 0.5 s is 125 ms of a busy 2-core machine's wall
    # clock (the node's defaults, 0.1 and 1 s, are for a real drone's wall clock).
    ap.add_argument("--odometry-timeout", type=float, default=0.5)
    ap.add_argument("--cloud-timeout", type=float, default=2.0)
    ap.add_argument("--cli", help="omnitopo, to run the same world and seed in process and compare coverage")
    ap.add_argument("--config", default="", help="run config YAML for both sides")
    args = ap.parse_args()

    work = tempfile.mkdtemp(prefix="omnitopo_closed_loop_")
    port = free_port()
    env = dict(os.environ)
    env.update({"ROS_MASTER_URI": f"http://127.0.0.1:{port}", "ROS_IP": "127.0.0.1", "ROS_HOSTNAME": "127.0.0.1",
                "ROS_HOME": work, "ROS_LOG_DIR": os.path.join(work, "log"), "PYTHONPATH": ""})
    # Debian's Python: the first python3 on PATH may lack the ROS modules roscore needs.
    env["PATH"] = "/usr/bin:/bin:" + env.get("PATH", "")
    started = []
    logs = {}

    def start(name, cmd):
        logs[name] = open(os.path.join(work, name + ".log"), "w")
        p = subprocess.Popen(cmd, env=env, stdout=logs[name], stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        started.append((p, name))
        print(f"closed_loop: started {name} (pid {p.pid})", flush=True)
        return p

    ok = False
    try:
        start("roscore", ["roscore", "-p", str(port)])
        master = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"])
        deadline = time.time() + 30
        while True:
            try:
                master.getSystemState("/closed_loop")
                break
            except OSError:
                if time.time() > deadline:
                    raise RuntimeError("roscore did not answer within 30 s")
                time.sleep(0.2)
        master.setParam("/closed_loop", "/use_sim_time", True)
        result = os.path.join(work, "result.json")
        drone = start("fake_drone", [args.drone, f"_world:={args.world}", f"_seed:={args.seed}",
                                     f"_rate_factor:={args.rate_factor}", f"_tracking_lag_s:={args.tracking_lag}",
                                     f"_max_sim_time_s:={args.max_sim_time}", f"_result:={result}",
                                     f"_config:={args.config}"])
        # The node flies the world's bounds (as the in-process run does); the drone knows them from the world file.
        bounds = world_bounds(args.world)
        # roscpp reads lists only from the parameter server (not from _name:= arguments): set them all there.
        for key, value in {"autostart": True, "seed": args.seed, "bounds_min": bounds[0], "bounds_max": bounds[1],
                           "planner_config": args.config, "unknown_for_test": 1,
                           "odometry_timeout_s": args.odometry_timeout, "cloud_timeout_s": args.cloud_timeout}.items():
            master.setParam("/closed_loop", "/omnitopo_node/" + key, value)
        node = start("omnitopo_node", [args.node])
        timeout = args.max_sim_time / args.rate_factor + 120
        try:
            drone.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            raise RuntimeError(f"the fake drone did not end within {timeout:.0f} s")
        cpu, rss = proc_figures(node.pid) if node.poll() is None else (float("nan"), float("nan"))
        with open(result) as f:
            r = json.load(f)
        st = r.get("node_status") or {}
        wall = r["wall_s"]
        lat = st.get("latency_ms", {})
        clouds = st.get("clouds", {})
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
        print(f"closed_loop: node CPU {cpu:.1f} s over {wall:.1f} s wall = {100 * cpu / wall:.1f} % of one core, "
              f"peak RSS {rss:.1f} MB")
        with open(os.path.join(work, "omnitopo_node.log")) as f:
            node_log = f.read()
        warned = "unknown parameter ~unknown_for_test" in node_log
        print(f"closed_loop: node warned about the unknown parameter by name: {warned}")
        failures = []
        if args.expect_finished and not r["finished"]:
            failures.append(f"not finished (end: {r['end']})")
        if r["collisions"] != 0:
            failures.append(f"{r['collisions']} collision(s)")
        if r["coverage"] < args.min_coverage:
            failures.append(f"coverage {r['coverage']:.4f} < {args.min_coverage}")
        if not warned:
            failures.append("no warning for the unknown parameter ~unknown_for_test")
        if args.cli:
            out = os.path.join(work, "in_process")
            cmd = [args.cli, "explore", "--world", args.world, "--seed", str(args.seed), "--out", out]
            if args.config:
                cmd += ["--config", args.config]
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=env)
            with open(os.path.join(out, "report.json")) as f:
                ip = json.load(f)
            diff = 100 * (r["coverage"] - ip["coverage"])
            print(f"closed_loop: in-process coverage {100 * ip['coverage']:.2f} % in {ip['sim_time_s']:.1f} s sim; "
                  f"closed loop - in process = {diff:+.2f} points")
            if abs(diff) > 1.0:
                failures.append(f"coverage {diff:+.2f} points from the in-process run (limit 1)")
        for f in failures:
            print("closed_loop: FAILED: " + f)
        ok = not failures
    finally:
        for p, name in reversed(started):
            stop(p, name)
        for f in logs.values():
            f.close()
        if not ok:
            for name in logs:
                path = os.path.join(work, name + ".log")
                print(f"---- {name} log (tail) ----")
                with open(path) as f:
                    print("".join(f.readlines()[-30:]))
    print("closed_loop: 1 passed, 0 failed" if ok else "closed_loop: 0 passed, 1 failed")
    return 0 if ok else 1


def world_bounds(path):
    """The bounds line of a world YAML, {min: [..], max: [..]}, as two lists."""
    with open(path) as f:
        for line in f:
            if line.startswith("bounds:"):
                text = line.split(":", 1)[1]
                lo = text.split("min:")[1].split("]")[0].strip(" [")
                hi = text.split("max:")[1].split("]")[0].strip(" [")
                return [float(x) for x in lo.split(",")], [float(x) for x in hi.split(",")]
    raise RuntimeError(f"{path}: no bounds line")


if __name__ == "__main__":
    sys.exit(main())
