#!/usr/bin/env python3
"""The watchdogs end to end over ROS1 (spec HARN-3 through the node's topics): for each case the fake drone flies
with omnitopo_node, then at --fault-at sim seconds injects it (stale_odometry, stale_clouds: stops publishing them;
nan_pose, time_back: one odometry message with a NaN position or stamped 1 s back; wrong_frame: one cloud in
another frame). Checks, in the order the setpoints arrived (no wall-clock bound): the node's setpoints fly until
the injection, then go from flying to a hover (zero velocity and acceleration) at one point that never moves again, that point is a position
the drone published as odometry, the status names the fault, and the node says it once (one ROS_ERROR). Prints
how long after the injection, in sim time, the first hover was stamped, and how far the vehicle was from it.
Every flight starts with odometry published before the sim clock runs (as a driver or a bag may): the node must
not time it against a clock of 0, which once made a watchdog fire at take-off.
Also: a bad parameter value stops the node with the parameter's name."""
import argparse
import shutil
import sys
import tempfile

from closed_loop import add_run_args, fly
from ros_session import Session

FAULT_NAME = {"stale_odometry": "stale odometry", "stale_clouds": "stale clouds", "nan_pose": "bad odometry",
              "time_back": "time jumped back", "wrong_frame": "cloud in an unexpected frame"}


def main():
    ap = argparse.ArgumentParser()
    add_run_args(ap)
    ap.add_argument("--fault-at", type=float, default=8.0, help="sim seconds into the flight")
    ap.add_argument("--faults", default=",".join(FAULT_NAME))
    args = ap.parse_args()

    session = Session(tempfile.mkdtemp(prefix="omnitopo_watchdogs_"))
    failures = []

    def check(ok, what):
        print(("ok: " if ok else "FAILED: ") + what, flush=True)
        if not ok:
            failures.append(what)

    try:
        session.start_roscore()
        session.master.setParam("/test", "/use_sim_time", True)
        for kind in args.faults.split(","):
            r, _, _, node_log = fly(session, args, kind, args.fault_at + 30.0,
                                    drone_params={"fault": kind, "fault_at_s": args.fault_at, "linger_s": 1.0,
                                                  "odometry_before_clock": 20})
            f = r.get("fault", {})
            st = r.get("node_status") or {}
            print(f"{kind}: end {r['end']}, status mode {st.get('mode')} fault {st.get('fault')}; "
                  f"{f.get('flying_setpoints_after')} flying then {f.get('hover_setpoints')} hover setpoints after "
                  f"the injection at {args.fault_at:.2f} s; first hover stamped "
                  f"{f.get('first_hover_stamp_s', float('nan')) - args.fault_at:+.3f} s after it, vehicle "
                  f"{f.get('vehicle_to_hold_m', float('nan')):.3f} m from the hold")
            check(r["end"] == "holding" and st.get("fault") == FAULT_NAME[kind],
                  f"{kind}: the node holds for '{FAULT_NAME[kind]}' (status: {st.get('mode')}, {st.get('fault')})")
            check(f.get("flying_setpoints_after", 0) + f.get("hover_setpoints", 0) == f.get("setpoints_after", -1)
                  and f.get("hover_setpoints", 0) >= 10,
                  f"{kind}: after the injection the setpoints fly, then hover at one point and never move again")
            # Arrival order, not stamps: the node may take a message before the /clock of its time.
            check(f.get("flying_at_injection") is True, f"{kind}: the setpoints flew until the injection")
            check(f.get("hold_is_a_measured_position") is True, f"{kind}: the hold is a position measured by odometry")
            alarms = [line for line in node_log.splitlines() if "ERROR" in line and "omnitopo:" in line]
            check(len(alarms) == 1 and FAULT_NAME[kind] in alarms[0],
                  f"{kind}: said once ({len(alarms)} ROS_ERROR: {alarms[:2]})")
            check(r["collisions"] == 0, f"{kind}: no collision")

        # A bad value: the node stops at once, naming the parameter.
        session.clear_params("/omnitopo_node/")
        session.set_params("/omnitopo_node/", {"setpoint_rate_hz": 500.0})
        node = session.start("bad_param_node", [args.node])
        rc = node.wait(timeout=60)
        log = session.log("bad_param_node")
        check(rc != 0 and "~setpoint_rate_hz" in log and "[50, 100]" in log,
              f"a bad ~setpoint_rate_hz stops the node naming it (exit {rc}: {log.strip().splitlines()[-1:]})")
    except Exception as e:  # noqa: BLE001 (any failure is reported with the logs)
        failures.append(f"{type(e).__name__}: {e}")
        print("FAILED: " + failures[-1])
    finally:
        session.stop_all()
    if failures:
        session.tails()
        print(f"watchdogs_over_ros: logs and results are kept in {session.work}")
    else:
        shutil.rmtree(session.work)
    print("watchdogs_over_ros: 1 passed, 0 failed" if not failures else "watchdogs_over_ros: 0 passed, 1 failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
