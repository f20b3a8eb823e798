"""One ROS1 session for the tests over ROS: roscore on 127.0.0.1 and a free port, processes started with its
environment, each stopped by its PID (SIGINT, then SIGKILL). Used by closed_loop.py and watchdogs_over_ros.py."""
import os
import signal
import socket
import subprocess
import time
import xmlrpc.client


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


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


class Session:
    def __init__(self, work):
        self.work = work
        self.port = free_port()
        self.env = dict(os.environ)
        self.env.update({"ROS_MASTER_URI": f"http://127.0.0.1:{self.port}", "ROS_IP": "127.0.0.1",
                         "ROS_HOSTNAME": "127.0.0.1", "ROS_HOME": work, "ROS_LOG_DIR": os.path.join(work, "log"),
                         "PYTHONPATH": ""})
        # rosconsole buffers stdout into a file; line by line, a node killed after a hang still leaves its log.
        self.env["ROSCONSOLE_STDOUT_LINE_BUFFERED"] = "1"
        # Debian's Python: the first python3 on PATH may lack the ROS modules roscore needs.
        self.env["PATH"] = "/usr/bin:/bin:" + self.env.get("PATH", "")
        self.started = []  # (process, name, log file)
        self.master = xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"])

    def start(self, name, cmd):
        """Starts cmd with its output in WORK/name.log."""
        log = open(self.log_path(name), "w")
        p = subprocess.Popen(cmd, env=self.env, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        self.started.append((p, name, log))
        print(f"ros_session: started {name} (pid {p.pid})", flush=True)
        return p

    def log_path(self, name):
        return os.path.join(self.work, name + ".log")

    def log(self, name):
        with open(self.log_path(name)) as f:
            return f.read()

    def start_roscore(self):
        self.start("roscore", ["roscore", "-p", str(self.port)])
        deadline = time.time() + 30
        while True:
            try:
                self.master.getSystemState("/test")
                return
            except OSError:
                if time.time() > deadline:
                    raise RuntimeError("roscore did not answer within 30 s")
                time.sleep(0.2)

    def set_params(self, prefix, params):
        """roscpp reads lists only from the parameter server (not from _name:= arguments): every one goes there."""
        for key, value in params.items():
            self.master.setParam("/test", prefix + key, value)

    def wait_params(self, names, proc, timeout=60.0):
        """The values of parameters that proc sets, once all of them are set; an error if proc ends first."""
        deadline = time.time() + timeout
        while True:
            got = [self.master.getParam("/test", n) for n in names]
            if all(code == 1 for code, _, _ in got):
                return [value for _, _, value in got]
            if proc.poll() is not None:
                raise RuntimeError(f"the process ended (exit {proc.returncode}) before it set {', '.join(names)}")
            if time.time() > deadline:
                raise RuntimeError(f"{', '.join(names)} not set within {timeout:.0f} s")
            time.sleep(0.05)

    def clear_params(self, prefix):
        try:
            self.master.deleteParam("/test", prefix.rstrip("/"))
        except xmlrpc.client.Fault:
            pass

    @staticmethod
    def stop(proc, name):
        if proc.poll() is not None:
            return
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            print(f"ros_session: {name} (pid {proc.pid}) ignored SIGINT; killing it", flush=True)
            proc.kill()
            proc.wait()

    def stop_all(self, keep_roscore=False):
        """Stops every process started (newest first), roscore last unless kept."""
        kept = []
        for p, name, log in reversed(self.started):
            if keep_roscore and name == "roscore":
                kept.append((p, name, log))
                continue
            self.stop(p, name)
            log.close()
        self.started = kept

    def tails(self, lines=30):
        for name in sorted(f[:-4] for f in os.listdir(self.work) if f.endswith(".log")):
            print(f"---- {name} log (tail) ----")
            with open(self.log_path(name)) as f:
                print("".join(f.readlines()[-lines:]))
