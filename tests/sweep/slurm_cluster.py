"""A real one-node Slurm cluster, started and stopped entirely under a directory the caller owns, for tests.

    with tempfile.TemporaryDirectory() as tmp, SlurmCluster(tmp) as cluster:
        jobid = cluster.sbatch(["--array=0-3", f"--output={tmp}/%A_%a.txt", "--wrap", "echo $SLURM_ARRAY_TASK_ID"])
        cluster.wait_idle(60)
        subprocess.run(["squeue"], env=cluster.env)   # any Slurm command, pointed at this cluster by SLURM_CONF

What runs, all from Debian 12's slurm-wlm (22.05) and munge packages, each in the foreground as a child of this
process (so a daemon that dies is seen at once, and reaped):
  - munged with its own key, socket, pid, log and seed files under root_dir/munge; Slurm is told the socket by
    AuthInfo=socket=..., so the system munge (if any) is neither needed nor touched.
  - slurmctld and slurmd (SlurmUser=SlurmdUser=root) on two free TCP ports chosen at start, node address 127.0.0.1,
    proctrack/linuxproc and task/none so no cgroup is needed (no cgroup.conf is written or read).

munged runs as the `munge` user (the way the package runs it), not as root with --force: --force turns every one
of munged's permission checks (key file, directories) into a warning, and those checks are the point of munge.
For the `munge` user to reach its directory, and because munged insists that every directory above its socket be
searchable by all, root_dir gets its execute bits set (search only: its listing stays private); every directory
above root_dir must already be searchable by all (/tmp is), otherwise __enter__ says so.

cluster.env is os.environ with SLURM_CONF pointing at this cluster's slurm.conf, less the caller's other SLURM_*,
SBATCH_*, SQUEUE_*, SINFO_* and SCONTROL_* settings (a test run inside a Slurm job would otherwise leak its job's
into every command). SchedulerParameters=batch_sched_delay=0: the default (3 s) spaces each wave of a 2-CPU
array by 3 s. slurmctld still starts nothing in its first ~3 s up, whatever is submitted (measured, 22.05).

Needs root (slurmd starts jobs as their owner). Any failure to start raises RuntimeError with one message that
says why and holds the tail of the relevant log; nothing is ever skipped silently. __exit__ (also run when
__enter__ fails half-way) cancels the jobs left, stops slurmd, kills any job step left, then stops slurmctld and
munged: SIGTERM to the pid in each pid file (and to the child we started), SIGKILL after stop_timeout seconds.
Should this process die without __exit__, each daemon gets SIGTERM from the kernel (PR_SET_PDEATHSIG).
slurmstepd (double-forked by slurmd) and slurmscriptd (orphaned as slurmctld exits) are not our children, so once
dead they wait for PID 1 to reap them: `ps` may list them as <defunct> for a while; nothing of theirs runs.
"""

import os
import pwd
import random
import re
import shutil
import signal
import socket
import stat
import subprocess
import time

_MARKER = "GAZELAB_SLURM_CLUSTER"  # set in the daemons' and the callers' environment: finds the job steps left
_SBIN = ("/usr/sbin", "/sbin", "/usr/bin", "/bin")


def _tail(path, lines=25):
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 16384))
            text = f.read().decode("utf-8", "replace")
    except OSError as e:
        return f"  (no {path}: {e.strerror})"
    got = text.splitlines()[-lines:]
    if not got:
        return f"  ({path} is empty)"
    return "\n".join("  " + line for line in got)


def _which(name):
    found = shutil.which(name) or shutil.which(name, path=os.pathsep.join(_SBIN))
    if found is None:
        raise RuntimeError(f"SlurmCluster: `{name}` not found (PATH and {', '.join(_SBIN)}); "
                           "install Debian's slurm-wlm and munge (scripts/setup.sh does)")
    return found


def _alive(pid):
    """True if pid is a live process (a zombie counts as dead: it runs nothing and only waits to be reaped)."""
    try:
        with open(f"/proc/{pid}/stat", "rb") as f:
            data = f.read()
    except OSError:
        return False
    return data[data.rindex(b")") + 2:][:1] not in (b"Z", b"X")


def _read_pid(path):
    try:
        with open(path) as f:
            return int(f.read().split()[0])
    except (OSError, ValueError, IndexError):
        return None


def _cmdline(pid):
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return f.read().replace(b"\0", b" ").decode("utf-8", "replace")
    except OSError:
        return ""


def _free_ports(n):
    """n distinct TCP ports nothing listens on, below the kernel's ephemeral range (so no outgoing connection,
    Slurm's own included, is handed one of them between now and the daemon's bind)."""
    low = 32768
    try:
        with open("/proc/sys/net/ipv4/ip_local_port_range") as f:
            low = int(f.read().split()[0])
    except (OSError, ValueError, IndexError):
        pass
    hi = max(low - 1, 12000)
    candidates = [p for p in range(10000, hi) if p not in (6817, 6818, 6819)]
    random.SystemRandom().shuffle(candidates)
    ports = []
    for p in candidates:
        s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        try:
            s.bind(("", p))
        except OSError:
            continue
        finally:
            s.close()
        ports.append(p)
        if len(ports) == n:
            return ports
    raise RuntimeError("SlurmCluster: no free TCP port found for slurmctld/slurmd")


def _set_pdeathsig():
    """In the daemon's child before exec: SIGTERM it if this process dies without running __exit__ (e.g. killed
    by a test runner's timeout), so no daemon outlives its test."""
    try:
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except Exception:  # best effort: __exit__ is the real stop
        pass


class SlurmCluster:
    def __init__(self, root_dir, start_timeout=30.0, stop_timeout=10.0, min_job_age=300):
        self.root_dir = os.path.realpath(root_dir)
        self.start_timeout = start_timeout
        self.stop_timeout = stop_timeout
        self.min_job_age = min_job_age
        self.host = socket.gethostname().split(".")[0]
        r = self.root_dir
        self.munge_dir = os.path.join(r, "munge")
        self.munge_socket = os.path.join(self.munge_dir, "munge.socket")
        self.conf_path = os.path.join(r, "etc", "slurm.conf")
        self.log_dir = os.path.join(r, "log")
        self.run_dir = os.path.join(r, "run")
        self.files = {  # daemon -> (pid file, log file)
            "munged": (os.path.join(self.munge_dir, "munged.pid"), os.path.join(self.munge_dir, "munged.log")),
            "slurmctld": (os.path.join(self.run_dir, "slurmctld.pid"), os.path.join(self.log_dir, "slurmctld.log")),
            "slurmd": (os.path.join(self.run_dir, "slurmd.pid"), os.path.join(self.log_dir, "slurmd.log")),
        }
        self.slurmctld_port = None
        self.slurmd_port = None
        self.env = None
        self.daemon_pids = {}  # daemon -> pid, as its pid file said once it was up
        self.startup_seconds = None
        self._procs = {}  # daemon -> Popen
        self._bin = {}

    # ---- start -------------------------------------------------------------------------------------------------

    def __enter__(self):
        t0 = time.monotonic()
        try:
            self._start()
        except BaseException as e:
            try:
                self._stop()
            except Exception as stop_error:  # the start error is the one to report; say the stop failed too
                if isinstance(e, RuntimeError):
                    raise RuntimeError(f"{e}\n(and stopping what had started failed: {stop_error})") from e
            raise
        self.startup_seconds = time.monotonic() - t0
        return self

    def _start(self):
        if os.geteuid() != 0:
            raise RuntimeError(f"SlurmCluster needs root (uid {os.geteuid()}): slurmd must start jobs as their "
                               "owner and slurmctld/slurmd run as SlurmUser=root")
        for name in ("munged", "munge", "unmunge", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "sinfo",
                     "scancel"):
            self._bin[name] = _which(name)
        try:
            munge_user = pwd.getpwnam("munge")
        except KeyError:
            raise RuntimeError("SlurmCluster: no `munge` user to run munged as (Debian's munge package creates it)")
        if not os.path.isdir(self.root_dir):
            raise RuntimeError(f"SlurmCluster: root_dir {self.root_dir} is not a directory")
        if len(self.munge_socket.encode()) > 100:
            raise RuntimeError(f"SlurmCluster: munge socket path {self.munge_socket} is too long for a Unix socket "
                               "(108 bytes); use a shorter root_dir")
        parent = os.path.dirname(self.root_dir)
        while True:
            if not os.stat(parent).st_mode & stat.S_IXOTH:
                raise RuntimeError(f"SlurmCluster: {parent} (above root_dir {self.root_dir}) is not searchable by "
                                   "all, which munged requires of every directory above its socket; put root_dir "
                                   "under /tmp (e.g. tempfile.TemporaryDirectory())")
            if parent == "/":
                break
            parent = os.path.dirname(parent)

        self.slurmctld_port, self.slurmd_port = _free_ports(2)
        self.env = dict(os.environ)
        self.env["SLURM_CONF"] = self.conf_path
        self.env[_MARKER] = self.root_dir
        for k in [k for k in self.env if k.startswith(("SLURM_", "SBATCH_", "SQUEUE_", "SINFO_", "SCONTROL_"))]:
            if k != "SLURM_CONF":  # a caller's own Slurm settings (or a job's, if run inside one) would leak in
                del self.env[k]

        os.chmod(self.root_dir, os.stat(self.root_dir).st_mode | 0o111)
        for d in (self.log_dir, self.run_dir, os.path.dirname(self.conf_path),
                  os.path.join(self.root_dir, "state"), os.path.join(self.root_dir, "spool")):
            os.makedirs(d, mode=0o755, exist_ok=True)
        self._start_munged(munge_user)
        self._write_conf()
        self._start_slurmctld()
        self._start_slurmd()

    def _probe(self, argv, input=None, text=True):
        """A readiness check: a command that hangs (Slurm's clients wait MessageTimeout for an unanswered port)
        counts as a failed check, so the start stays bounded."""
        try:
            return subprocess.run(argv, env=self.env, input=input, capture_output=True, text=text, timeout=15)
        except subprocess.TimeoutExpired as e:
            said = f"{argv[0]} timed out after {e.timeout} s"
            return subprocess.CompletedProcess(argv, -1, "" if text else b"", said if text else said.encode())

    def _spawn(self, name, argv, **kw):
        out = open(os.path.join(self.log_dir if name != "munged" else self.munge_dir, f"{name}.stdout"), "wb")
        try:
            self._procs[name] = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                                                 env=self.env, cwd=self.root_dir, start_new_session=True,
                                                 preexec_fn=_set_pdeathsig, **kw)
        finally:
            out.close()

    def _failure(self, name, why, hint=True):
        """One RuntimeError: what went wrong, the daemon's last fatal/error line, then the tail of its log (or of
        its stdout/stderr, where it stopped before opening its log)."""
        log = self.files[name][1]
        stdout = os.path.join(os.path.dirname(log), f"{name}.stdout")
        if not (os.path.exists(log) and os.path.getsize(log) > 0) and os.path.exists(stdout):
            log = stdout
        tail = _tail(log)
        worst = [line.strip() for line in tail.splitlines() if re.search(r"\b(fatal|error)\b", line, re.I)]
        fatal = [line for line in worst if re.search(r"\bfatal\b", line, re.I)]
        said = f" (last: {(fatal or worst)[-1]})" if worst and hint else ""
        return RuntimeError(f"SlurmCluster: {name} {why}{said}\n--- tail of {log}:\n{tail}")

    def _check_alive(self):
        for name, p in self._procs.items():
            if p.poll() is not None:
                if p.returncode < 0:
                    raise self._failure(name, f"was killed by {signal.Signals(-p.returncode).name}", hint=False)
                raise self._failure(name, f"exited with status {p.returncode}")

    def _start_munged(self, user):
        os.makedirs(self.munge_dir, mode=0o711, exist_ok=True)
        os.chmod(self.munge_dir, 0o711)  # munged: its socket's directory searchable by all, writable only by it
        key = os.path.join(self.munge_dir, "munge.key")
        with open(os.open(key, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600), "wb") as f:
            f.write(os.urandom(1024))
        for path in (self.munge_dir, key):
            os.chown(path, user.pw_uid, user.pw_gid)
        pid_file, log = self.files["munged"]
        self._spawn("munged", [self._bin["munged"], "--foreground", f"--key-file={key}",
                               f"--socket={self.munge_socket}", f"--pid-file={pid_file}", f"--log-file={log}",
                               f"--seed-file={os.path.join(self.munge_dir, 'munged.seed')}"],
                    user=user.pw_uid, group=user.pw_gid, extra_groups=[])
        deadline = time.monotonic() + self.start_timeout
        while True:
            self._check_alive()
            if os.path.exists(self.munge_socket) and _read_pid(pid_file):
                enc = self._probe([self._bin["munge"], "-n", "-S", self.munge_socket], text=False)
                dec = self._probe([self._bin["unmunge"], "-S", self.munge_socket], input=enc.stdout, text=False)
                if enc.returncode == 0 and dec.returncode == 0:
                    break
            if time.monotonic() > deadline:
                raise self._failure("munged", f"did not answer `munge -n | unmunge` on {self.munge_socket} within "
                                    f"{self.start_timeout:.0f} s")
            time.sleep(0.05)
        self.daemon_pids["munged"] = _read_pid(pid_file)

    def _write_conf(self):
        cpus = len(os.sched_getaffinity(0))
        with open("/proc/meminfo") as f:
            kib = int(re.search(r"^MemTotal:\s+(\d+)", f.read(), re.M).group(1))
        mib = kib // 1024
        real_memory = max(64, mib - max(256, mib // 20))  # slurmd drains a node that has less than it says
        r = self.root_dir
        lines = [
            f"# Written by tests/sweep/slurm_cluster.py for a throw-away one-node cluster under {r}.",
            "ClusterName=gazelab-test",
            f"SlurmctldHost={self.host}(127.0.0.1)",
            f"SlurmctldPort={self.slurmctld_port}",
            f"SlurmdPort={self.slurmd_port}",
            "SlurmUser=root",
            "SlurmdUser=root",
            "AuthType=auth/munge",
            "CredType=cred/munge",
            f"AuthInfo=socket={self.munge_socket}",
            f"StateSaveLocation={r}/state",
            f"SlurmdSpoolDir={r}/spool",
            f"SlurmctldPidFile={self.files['slurmctld'][0]}",
            f"SlurmdPidFile={self.files['slurmd'][0]}",
            f"SlurmctldLogFile={self.files['slurmctld'][1]}",
            f"SlurmdLogFile={self.files['slurmd'][1]}",
            "SlurmctldDebug=info",
            "SlurmdDebug=info",
            "ProctrackType=proctrack/linuxproc",
            "TaskPlugin=task/none",
            "JobAcctGatherType=jobacct_gather/none",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_Core",
            "ReturnToService=2",
            "MpiDefault=none",
            "JobCompType=jobcomp/none",
            "AccountingStorageType=accounting_storage/none",
            f"MinJobAge={self.min_job_age}",
            "MailProg=/bin/true",
            "SchedulerType=sched/backfill",
            "SchedulerParameters=batch_sched_delay=0",
            f"NodeName={self.host} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={real_memory} State=UNKNOWN",
            f"PartitionName=test Nodes={self.host} Default=YES State=UP MaxTime=INFINITE",
        ]
        with open(self.conf_path, "w") as f:
            f.write("\n".join(lines) + "\n")

    def _start_slurmctld(self):
        self._spawn("slurmctld", [self._bin["slurmctld"], "-D", "-f", self.conf_path])
        deadline = time.monotonic() + self.start_timeout
        while True:
            self._check_alive()
            ping = self._probe([self._bin["scontrol"], "ping"])
            if ping.returncode == 0 and " is UP" in ping.stdout:
                break
            if time.monotonic() > deadline:
                raise self._failure("slurmctld", f"did not answer `scontrol ping` within {self.start_timeout:.0f} s "
                                    f"(it said: {(ping.stdout + ping.stderr).strip()!r})")
            time.sleep(0.1)
        self.daemon_pids["slurmctld"] = _read_pid(self.files["slurmctld"][0])

    def _start_slurmd(self):
        self._spawn("slurmd", [self._bin["slurmd"], "-D", "-f", self.conf_path, "-N", self.host])
        deadline = time.monotonic() + self.start_timeout
        state = ""
        while True:
            self._check_alive()
            got = self._probe([self._bin["sinfo"], "-h", "-o", "%T"])
            state = (got.stdout + got.stderr).strip()
            if got.returncode == 0 and state == "idle":
                break
            if time.monotonic() > deadline:
                node = self._probe([self._bin["scontrol"], "show", "node", self.host])
                raise self._failure("slurmd", f"node {self.host} not idle within {self.start_timeout:.0f} s "
                                    f"(sinfo says {state!r}; scontrol show node: {' '.join(node.stdout.split())})"
                                    f"\n--- tail of {self.files['slurmctld'][1]}:\n"
                                    f"{_tail(self.files['slurmctld'][1], 10)}")
            time.sleep(0.1)
        self.daemon_pids["slurmd"] = _read_pid(self.files["slurmd"][0])

    # ---- helpers -----------------------------------------------------------------------------------------------

    def _run(self, argv, timeout=30):
        return subprocess.run(argv, env=self.env, capture_output=True, text=True, timeout=timeout)

    def sbatch(self, args):
        """Runs `sbatch --parsable ARGS` against this cluster; returns the job id (a string)."""
        got = self._run([self._bin["sbatch"], "--parsable", *args])
        if got.returncode != 0:
            raise RuntimeError(f"sbatch {' '.join(args)} failed ({got.returncode}): {got.stderr.strip()}")
        return got.stdout.strip().split(";")[0]

    def squeue(self):
        got = self._run([self._bin["squeue"], "-h"])
        if got.returncode != 0:
            raise RuntimeError(f"squeue failed ({got.returncode}): {got.stderr.strip()}")
        return got.stdout

    def wait_idle(self, timeout=60.0):
        """Waits until `squeue -h` is empty; RuntimeError with what squeue still shows after timeout seconds."""
        deadline = time.monotonic() + timeout
        while True:
            self._check_alive()
            left = self.squeue()
            if not left.strip():
                return
            if time.monotonic() > deadline:
                raise RuntimeError(f"SlurmCluster: jobs still queued after {timeout:.0f} s:\n{left}")
            time.sleep(0.1)

    def job_states(self, jobid):
        """The JobState= of every record `scontrol show job JOBID` prints (one per task for an array's id)."""
        got = self._run([self._bin["scontrol"], "show", "job", str(jobid)])
        if got.returncode != 0:
            raise RuntimeError(f"scontrol show job {jobid} failed ({got.returncode}): {got.stderr.strip()}")
        return re.findall(r"\bJobState=(\S+)", got.stdout)

    def job_state(self, jobid):
        """JobState= of a job (e.g. COMPLETED, CANCELLED); for an array's id, the state its tasks share, or the
        distinct states joined by ',' while they differ. Jobs stay visible for MinJobAge (300 s) after ending."""
        states = self.job_states(jobid)
        if not states:
            raise RuntimeError(f"scontrol show job {jobid}: no JobState in its answer")
        return ",".join(sorted(set(states)))

    # ---- stop --------------------------------------------------------------------------------------------------

    def __exit__(self, *exc):
        self._stop()
        return False

    def _daemon_pids(self, name):
        pids = set()
        p = self._procs.get(name)
        if p is not None and p.poll() is None:
            pids.add(p.pid)
        pid = _read_pid(self.files[name][0])
        if pid and _alive(pid) and name in _cmdline(pid):
            pids.add(pid)
        return pids

    def _kill(self, pids, sig):
        for pid in pids:
            try:
                os.kill(pid, sig)
            except ProcessLookupError:
                pass

    def _wait_gone(self, pids, timeout):
        deadline = time.monotonic() + timeout
        while True:
            for p in self._procs.values():
                p.poll()  # reaps our children
            left = {pid for pid in pids if _alive(pid)}
            if not left or time.monotonic() > deadline:
                return left
            time.sleep(0.05)

    def _stop_daemon(self, name):
        pids = self._daemon_pids(name)
        if pids:
            self._kill(pids, signal.SIGTERM)
            if self._wait_gone(pids, self.stop_timeout):
                self._kill(pids, signal.SIGKILL)
                if self._wait_gone(pids, 5):
                    return f"{name} (pid {sorted(pids)}) survived SIGKILL"
        p = self._procs.pop(name, None)
        if p is not None:
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                return f"{name} (pid {p.pid}) did not exit"
        return None

    def _leftover_pids(self, spare):
        """Processes of this cluster not yet stopped: those whose environment names it (slurmstepd inherits
        slurmd's, a job its sbatch's) and all their descendants. Never this process nor its ancestors, nor a
        daemon in spare or its own helpers (slurmctld's slurmscriptd: slurmctld waits for it when it stops)."""
        marker = f"{_MARKER}={self.root_dir}".encode()
        parent, marked = {}, set()
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            pid = int(entry)
            try:
                with open(f"/proc/{pid}/stat", "rb") as f:
                    data = f.read()
                parent[pid] = int(data[data.rindex(b")") + 2:].split()[1])
                with open(f"/proc/{pid}/environ", "rb") as f:
                    if marker in f.read().split(b"\0"):
                        marked.add(pid)
            except (OSError, ValueError, IndexError):
                continue

        def ancestors(pid):
            seen = []
            while pid in parent and pid not in seen and pid > 1:
                seen.append(pid)
                pid = parent[pid]
            return seen

        me = set(ancestors(os.getpid())) | {os.getpid()}
        spare = set(spare)
        found = set()
        for pid in parent:
            line = ancestors(pid)
            if pid in me or spare.intersection(line):
                continue
            if marked.intersection(line):  # marked itself, or a descendant of a marked process
                found.add(pid)
        return {pid for pid in found if _alive(pid)}

    def _kill_leftovers(self, spare):
        if self.env is None:
            return None
        left = self._leftover_pids(spare)
        if not left:
            return None
        self._kill(left, signal.SIGKILL)
        still = self._wait_gone(left, 5)
        return f"processes {sorted(still)} survived SIGKILL" if still else None

    def _stop(self):
        problems = []
        if self.env is not None and self._procs.get("slurmctld") and self._procs["slurmctld"].poll() is None:
            try:  # jobs still queued or running: let Slurm end them before its daemons go
                ids = self._run([self._bin["squeue"], "-h", "-o", "%A"], timeout=10).stdout.split()
                if ids:
                    self._run([self._bin["scancel"], "--full", "--quiet", *ids], timeout=10)
                    deadline = time.monotonic() + 5
                    while self.squeue().strip() and time.monotonic() < deadline:
                        time.sleep(0.1)
            except (RuntimeError, OSError, subprocess.TimeoutExpired):
                pass
        problems.append(self._stop_daemon("slurmd"))
        # Job steps (slurmstepd and what it started) outlive slurmd by design; slurmctld and munged, still up,
        # carry the same marker and are stopped gently below, then anything else of ours goes.
        problems.append(self._kill_leftovers(self._daemon_pids("slurmctld") | self._daemon_pids("munged")))
        for name in ("slurmctld", "munged"):
            problems.append(self._stop_daemon(name))
        problems.append(self._kill_leftovers(set()))
        problems = [p for p in problems if p]
        if problems:
            raise RuntimeError("SlurmCluster: stop failed: " + "; ".join(problems))
