"""ternary-repro benchmark suite: ratios measured side by side in one run.

    python benchmarks/run.py            # all six sections (about 3-4 minutes on 2 cores)
    python benchmarks/run.py 1 2        # only some sections

    python benchmarks/run.py --markdown # tables as Markdown (for benchmarks/README.md)

Sections: 1 one refinement step (subdiv vs scipy.signal.upfirdn vs the memory-traffic floor,
also with a busy process that the benchmark starts itself; and a new process's first float
refinement with fresh vs warm kernel caches), 2 Table 2 as the adaptive supremum
(every reading, against plain mpmath at every point of the same finest levels), 3 the whole
workflow (clean rebuild: wall and CPU time of the whole process tree, Python processes, CPU per rule
from Snakemake's ``benchmark:`` files, beside the per-job cost of a one-rule Snakefile; no-op vs a
one-rule Snakefile, dry run at both sweep scales, the Slurm plugin's import-time probe), 4 sweep
throughput (fast exact path vs the Fraction path), 5 scaling of time and peak memory with the
level k, 6 exact Hölder regularity (joint spectral radius) against the sufficient norm test.
Timings are medians of several runs (wall clock, time.perf_counter); every target is printed
as a ratio against its baseline measured in the same run, with met / not met, and the machine
load is printed with each section (the machine may be shared: compare ratios, not times).
A missing package (scipy for upfirdn, numba: both core dependencies) is said so, and everything
else runs.
"""

from __future__ import annotations

import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import tracemalloc
from fractions import Fraction
from pathlib import Path

import mpmath
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from subdiv import _kernels, supremum  # noqa: E402
from subdiv.families import alshammari_rules, bspline  # noqa: E402
from subdiv.limit import basic_limit_at_integers, limit_values  # noqa: E402
from subdiv.refine import Sequence, _full_step_numpy, refine  # noqa: E402
from subdiv.repro.checkout import copy_checkout  # noqa: E402
from subdiv.repro.table2 import certified_digits, error_g1, error_g2, table2_errors, variant_h, variant_psi  # noqa: E402


def median_time(fn, repeat=5, warmup=1):
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


MARKDOWN = False
RECORD = False
SUMMARY: list[list[str]] = []


def table(headers, rows):
    if MARKDOWN:
        print("| " + " | ".join(str(h) for h in headers) + " |")
        print("|" + "---|" * len(headers))
        for r in rows:
            print("| " + " | ".join(str(v) for v in r) + " |")
        print()
        return
    widths = [max(len(str(h)), *(len(str(r[i])) for r in rows)) for i, h in enumerate(headers)]
    line = "  ".join(str(h).rjust(w) for h, w in zip(headers, widths))
    print(line)
    print("-" * len(line))
    for r in rows:
        print("  ".join(str(v).rjust(w) for v, w in zip(r, widths)))
    print()


def machine():
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
        f"numpy {np.__version__}, numba kernel: {_kernels.HAVE_NUMBA}, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}"
    )
    print(load_note())
    print()


# ---------------------------------------------------------------- helpers: load, targets
def load_note() -> str:
    """The machine load right now (shared machines: ratios are meaningful, absolute times less so)."""
    try:
        la = os.getloadavg()
        with open("/proc/loadavg", encoding="ascii") as fh:
            running = fh.read().split()[3]
    except (OSError, AttributeError, IndexError):  # pragma: no cover - not Linux
        return "load: unknown"
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover
        cores = os.cpu_count()
    return (
        f"load average {la[0]:.2f} / {la[1]:.2f} / {la[2]:.2f} (1/5/15 min), runnable/total tasks {running}, "
        f"{cores} cores in this process's affinity mask"
    )


def target(name: str, ratio: float, goal: float, *, at_most: bool = False, unit: str = "x") -> None:
    """Print one target as a ratio against its baseline, with met / not met; keep it for the summary."""
    ok = ratio <= goal if at_most else ratio >= goal
    rel = "<=" if at_most else ">="
    line = [name, f"{ratio:.2f}{unit}", f"{rel} {goal:g}{unit}", "met" if ok else "NOT met"]
    SUMMARY.append(line)
    print(f"target: {line[0]}: {line[1]} (target {line[2]}): {line[3]}")


class busy_process:
    """A competing CPU-bound process (started and stopped by the benchmark itself, by pid)."""

    def __enter__(self):
        self.proc = subprocess.Popen([sys.executable, "-c", "while True: pass"])
        time.sleep(1.0)
        return self

    def __exit__(self, *exc):
        self.proc.kill()
        self.proc.wait()


# ---------------------------------------------------------------- section 1
def _upfirdn():
    try:
        from scipy.signal import upfirdn
    except ModuleNotFoundError:
        return None
    return upfirdn


def interleaved_times(fns, repeat=5, warmup=1):
    """Medians of the functions timed in turn (a, b, c, a, b, c, ...): each alternative sees the
    same changes of machine load, so their ratios stay meaningful on a shared machine."""
    for _ in range(warmup):
        for fn in fns:
            fn()
    times = [[] for _ in fns]
    for _ in range(repeat):
        for fn, ts in zip(fns, times):
            t0 = time.perf_counter()
            fn()
            ts.append(time.perf_counter() - t0)
    return [statistics.median(ts) for ts in times]


def _refine_case(name, mask, n, upfirdn, rep):
    coeffs = [float(c) for c in mask.coefficients]
    x = np.random.default_rng(1).standard_normal(n)
    seq = Sequence(x, 0)

    def floor():
        out = np.empty(3 * n)
        out.fill(1.0)

    fns = [lambda: refine(mask, seq, 1, boundary="full"), lambda: _full_step_numpy(x, coeffs, 3), floor]
    if upfirdn is not None:
        fns.append(lambda: upfirdn(coeffs, x, up=3))
    t_sub, t_np, t_floor, *t_up = interleaved_times(fns, rep)
    ours = refine(mask, seq, 1, boundary="full").values
    row = [name, f"{n:.0e}", f"{t_sub * 1e3:.2f}"]
    if upfirdn is not None:
        t_up = t_up[0]
        ref = upfirdn(coeffs, x, up=3)[: ours.shape[0]]
        err = float(np.max(np.abs(ours - ref)) / np.max(np.abs(ref)))
        row += [f"{t_up * 1e3:.2f}", f"{t_up / t_sub:.2f}x"]
    else:
        t_up, err = None, float("nan")
        row += ["-", "-"]
    row += [
        f"{t_np * 1e3:.2f}",
        f"{t_np / t_sub:.2f}x",
        f"{t_floor * 1e3:.2f}",
        f"{t_sub / t_floor:.2f}x",
        "-" if t_up is None else f"{err:.1e}",
    ]
    return row, (None if t_up is None else t_up / t_sub)


def section1():
    print("== 1. One refinement step, float64 (full convolution, arity 3) ==")
    print(load_note())
    upfirdn = _upfirdn()
    if upfirdn is None:
        print(
            "scipy is not installed: the upfirdn comparison is skipped -- reinstall the project "
            "(pip install -e .: scipy is a core dependency); the other columns are measured"
        )
    rows, ratios = [], []
    for name, mask in (("b3 (9 taps)", bspline(3)), ("R_A 5/7 (11 taps)", alshammari_rules(Fraction(5, 7)))):
        for n in (10**4, 10**6, 10**7):
            row, ratio = _refine_case(name, mask, n, upfirdn, 7 if n <= 10**6 else 5)
            rows.append(row)
            ratios.append((f"{name.split(' (')[0]} n={n:.0e}", ratio))
    with busy_process():
        note = load_note()
        for n in (10**4, 10**6):
            row, ratio = _refine_case(
                "R_A 5/7, busy process", alshammari_rules(Fraction(5, 7)), n, upfirdn, 7
            )
            rows.append(row)
            ratios.append((f"R_A n={n:.0e} with a busy process", ratio))
    table(
        [
            "mask",
            "n",
            "subdiv ms",
            "upfirdn ms",
            "upfirdn/subdiv",
            "numpy-path ms",
            "numpy/subdiv",
            "floor ms",
            "subdiv/floor",
            "rel. diff",
        ],
        rows,
    )
    print(f"(busy-process rows measured under: {note})")
    first_call_cost()
    for label, ratio in ratios:
        if ratio is None:
            print(f"target: upfirdn/subdiv {label}: not measured -- scipy is not installed")
        else:
            target(f"upfirdn/subdiv {label}", ratio, 2)
    print()


_FIRST_CALL = (
    "import time; t0 = time.perf_counter(); import numpy as np; from subdiv.families import bspline; "
    "from subdiv.refine import Sequence, refine; t1 = time.perf_counter(); "
    "refine(bspline(3), Sequence(np.linspace(0, 1, 1000), 0), 1); "
    "print(f'{t1 - t0:.4f} {time.perf_counter() - t1:.4f}')"
)


def first_call_cost(repeat: int = 3) -> None:
    """A new process's first float refinement with fresh caches (the unrolled kernels generated
    into an empty SUBDIV_CACHE_DIR, numba compiling into an empty NUMBA_CACHE_DIR) and with warm
    ones (the same directories again), interleaved; medians of ``repeat`` pairs."""
    if not _kernels.HAVE_NUMBA:
        print("first call: numba kernel not in use (numpy path; nothing is generated or compiled)")
        return
    cold, warm, imports = [], [], []
    for _ in range(repeat):
        with tempfile.TemporaryDirectory(prefix="subdiv-bench-cache-") as d:
            env = dict(
                os.environ, SUBDIV_CACHE_DIR=str(Path(d) / "subdiv"), NUMBA_CACHE_DIR=str(Path(d) / "numba")
            )
            env.pop("SUBDIV_NO_NUMBA", None)
            for bucket in (cold, warm):
                t0 = time.perf_counter()
                out = subprocess.run(
                    [sys.executable, "-c", _FIRST_CALL],
                    env=env,
                    capture_output=True,
                    text=True,
                    check=True,
                    cwd=ROOT,
                )
                bucket.append(time.perf_counter() - t0)
                imports.append(float(out.stdout.split()[0]))
    c, w = statistics.median(cold), statistics.median(warm)
    print(
        f"first float refinement in a new process (whole process, imports {statistics.median(imports):.2f} s "
        f"included): fresh caches {c:.2f} s, warm caches {w:.2f} s (generate the unrolled kernels + numba "
        f"compile: {c - w:.2f} s, once per user and numba version)"
    )
    print(load_note())


# ---------------------------------------------------------------- section 2
def _plain_error(psi, h, k, dps, func):
    """Plain per-point mpmath: refine k times point by point, convolve with phi, compare."""
    with mpmath.workdps(dps + 10):
        mask = alshammari_rules(psi)
        a = {p: mpmath.mpf(c.numerator) / c.denominator for p, c in mask.symbol.items()}
        phi = basic_limit_at_integers(mask)
        phiv = {int(i): mpmath.mpf(v.numerator) / v.denominator for i, v in zip(phi.indices(), phi.values)}
        hm = mpmath.mpf(h.numerator) / h.denominator
        g = (lambda x: x**4) if func == "g1" else (lambda x: x**4 * mpmath.cos(x))
        n_hi = int(-(-Fraction(1, 10) // h)) + 5
        lam = {n: g(n * hm) for n in range(-5, n_hi + 1)}
        for _ in range(k):
            new = {}
            lo, hi = min(lam), max(lam)
            for alpha in range(3 * lo + mask.offset + len(mask) - 3, 3 * (hi + 1) + mask.offset):
                total = mpmath.mpf(0)
                # only the stencil: alpha - 3 beta in the mask support
                b_lo = max(lo, -((-(alpha - mask.offset - len(mask) + 1)) // 3))
                b_hi = min(hi, (alpha - mask.offset) // 3)
                for beta in range(b_lo, b_hi + 1):
                    c = a.get(alpha - 3 * beta)
                    if c is not None:
                        total += c * lam[beta]
                new[alpha] = total
            lam = new
        j_hi = int(Fraction(1, 10) * 3**k / h)
        step = hm / 3**k
        worst = mpmath.mpf(0)
        for j in range(0, j_hi + 1):
            f = mpmath.fsum(v * lam[j - t] for t, v in phiv.items())
            worst = max(worst, abs(f - g(j * step)))
        return worst


def section2(dps=50, extra=20):
    print(
        "== 2. Table 2: adaptive supremum on [0, 1/10] (subdiv.supremum), every reading, both functions, "
        "i0 = 1..7 =="
    )
    import yaml

    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text(encoding="utf-8"))["alshammari2025"][
        "table2"
    ]
    variants = cfg["variants"]
    t0 = time.perf_counter()
    per_reading = {}
    for variant in variants:
        t1 = time.perf_counter()
        rows = table2_errors(
            variant,
            i0_values=variant.get("i0", cfg["i0"]),
            dps=dps,
            report_digits=4,
            search=cfg.get("search"),
        )
        per_reading[variant["name"]] = (rows, time.perf_counter() - t1)
    t_all = time.perf_counter() - t0
    out = []
    for name, (rows, secs) in per_reading.items():
        proven = sum(r[f"{g}_status"] == "proven" for r in rows for g in ("g1", "g2"))
        out.append(
            [
                name,
                f"{secs:.2f}",
                f"{proven}/{2 * len(rows)}",
                rows[-1]["i0"],
                rows[-1]["g1"],
                rows[-1]["g1_describe"],
            ]
        )
    table(["reading", "seconds", "values proven", "last i0", "g1 there", "status"], out)
    # baselines on one reading, same run: the former fixed-grid maximum (level i0 + 2, exact g1, g2 at two
    # precisions), and a plain per-point mpmath evaluation of the same quantity the adaptive search
    # finds: every point of the finest level the adaptive search reached (i0 = 1..5: the full grids
    # of i0 >= 6 take minutes)
    variant = next(v for v in variants if v["name"] == "eq5_relative")
    supremum.clear_caches()  # from cold, like the baseline (which computes phi anew)
    t0, c0 = time.perf_counter(), time.process_time()
    rows = table2_errors(variant, i0_values=range(1, 6), dps=dps, report_digits=4, search=cfg.get("search"))
    t_adaptive, c_adaptive = time.perf_counter() - t0, time.process_time() - c0
    t0 = time.perf_counter()
    for i0 in range(1, 8):
        mask, h = alshammari_rules(variant_psi(variant, i0)), variant_h(variant, i0)
        error_g1(mask, h, 2)
        certified_digits(error_g2(mask, h, 2, dps), error_g2(mask, h, 2, dps + extra), dps)
    t_fixed = time.perf_counter() - t0
    t0, c0 = time.perf_counter(), time.process_time()
    for row in rows:
        psi, h = variant_psi(variant, row["i0"]), variant_h(variant, row["i0"])
        for func in ("g1", "g2"):
            _plain_error(psi, h, row[f"{func}_levels"], dps, func)
    t_plain, c_plain = time.perf_counter() - t0, time.process_time() - c0
    print(load_note())
    print(f"all {len(variants)} readings x 2 functions: {t_all:.2f} s")
    target("Table 2, every reading (s)", t_all, 15, at_most=True, unit=" s")
    print(
        f"eq5_relative, i0 = 1..5: adaptive supremum {t_adaptive:.2f} s ({c_adaptive:.2f} CPU-s); plain mpmath at "
        f"every point of the same finest levels {t_plain:.2f} s ({c_plain:.2f} CPU-s)"
    )
    # both run in this process, one after the other: the CPU-time ratio is the one other load does not
    # distort (wall clock shown beside it)
    print(f"wall-clock ratio: {t_plain / t_adaptive:.2f}x")
    target("Table 2, plain mpmath / adaptive supremum (CPU time)", c_plain / c_adaptive, 30)
    print(
        f"(the former fixed-grid maximum at level i0 + 2, i0 = 1..7, a different and smaller quantity: {t_fixed:.2f} s)"
    )
    print()


# ---------------------------------------------------------------- section 3
def _timed_run(cmd, cwd) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    return time.perf_counter() - t0


def _startup_comparison(repo: Path, trivial: Path, repeat: int = 3) -> tuple[float, float]:
    """Median no-op of ``snakemake all`` here and of a one-rule Snakefile, runs interleaved."""
    ours, one = [], []
    for _ in range(repeat):
        ours.append(
            _timed_run([sys.executable, "-m", "snakemake", "--cores", "2", "--quiet", "all", "all"], repo)
        )
        one.append(_timed_run([sys.executable, "-m", "snakemake", "-c1", "-q", "all"], trivial))
    return statistics.median(ours), statistics.median(one)


def slurm_probe() -> tuple[float, str]:
    """What snakemake-executor-plugin-slurm does at import -- at every Snakemake start, whatever
    the profile, because Snakemake imports every installed executor plugin to build its command
    line before it reads a profile: if ``sinfo`` is on PATH it runs ``scontrol show config``
    (timeout 10 s) for the help text of ``--slurm-status-command``.  Returns the seconds that
    probe takes here (0 when it does not run) and a description."""
    import importlib.util

    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:  # (importing it would probe)
        return 0.0, "the Slurm executor plugin is not installed: nothing probes Slurm"
    if shutil.which("sinfo") is None:
        return 0.0, "no Slurm client tools on PATH: the Slurm plugin's import-time probe does not run"
    t0 = time.perf_counter()
    try:
        res = subprocess.run(["scontrol", "show", "config"], capture_output=True, text=True, timeout=10)
        answered = res.returncode == 0
    except (OSError, subprocess.TimeoutExpired):
        answered = False
    secs = min(time.perf_counter() - t0, 10.0)
    conf = os.environ.get("SLURM_CONF", "/etc/slurm/slurm.conf")
    if answered:
        why = "a controller answers"
    elif os.path.exists(conf):
        why = (
            f"no controller answers but {conf} names one, so scontrol retries for MessageTimeout: every "
            "Snakemake start waits this long (.ci/slurm-down moves the file aside)"
        )
    else:
        why = "no client configuration, so scontrol fails at once"
    return secs, (
        f"client tools on PATH; the plugin's import-time 'scontrol show config' takes {secs:.2f} s ({why})"
    )


def _parse_path_imports(repo: Path) -> str:
    code = (
        "import sys; import subdiv.repro.artifacts, subdiv.repro.config, subdiv.repro.sweeps, subdiv.repro.claims; "
        "print(', '.join(f'{m}: {m in sys.modules}' for m in ('matplotlib.pyplot', 'numba', 'scipy')))"
    )
    res = subprocess.run([sys.executable, "-c", code], cwd=repo, capture_output=True, text=True)
    return res.stdout.strip() or res.stderr.strip()[-300:]


_COUNTER = """import os, sys
if os.environ.get("TERNARY_BENCH_PROCESSES"):
    import atexit, resource

    def _own_cpu(path=os.environ["TERNARY_BENCH_PROCESSES"], pid=os.getpid()):
        ru = resource.getrusage(resource.RUSAGE_SELF)
        with open(path, "a") as fh:
            fh.write(f"exit {pid} {ru.ru_utime + ru.ru_stime:.3f}\\n")

    with open(os.environ["TERNARY_BENCH_PROCESSES"], "a") as _fh:
        _fh.write(f"start {os.getpid()} {' '.join(sys.argv[:1])}\\n")
    atexit.register(_own_cpu)
"""


def _counted_run(cmd, cwd, tmp: Path) -> dict:
    """:func:`_measured_run` that also counts the Python processes of the tree (a sitecustomize
    on PYTHONPATH appends one line per interpreter start to a file)."""
    hook = tmp / "count-processes"
    hook.mkdir(exist_ok=True)
    (hook / "sitecustomize.py").write_text(_COUNTER)
    tally = tmp / f"processes-{time.monotonic_ns()}.txt"
    tally.write_text("")
    env = {
        **os.environ,
        "TERNARY_BENCH_PROCESSES": str(tally),
        "PYTHONPATH": os.pathsep.join([str(hook), str(cwd / "src"), os.environ.get("PYTHONPATH", "")]).rstrip(
            os.pathsep
        ),
    }
    run = _measured_run(cmd, cwd, env)
    lines = [line.split(" ", 2) for line in tally.read_text().splitlines()]
    run["processes"] = sum(kind == "start" for kind, *_ in lines)
    own = {int(pid): float(cpu) for kind, pid, cpu in lines if kind == "exit"}
    run["main_cpu"] = own.get(run["pid"], float("nan"))  # the process we started: Snakemake's own
    return run


def _rule_of(rel: str) -> str:
    """The rule of a benchmark file ``logs/benchmarks/<rel>`` (the paths of workflow/rules/*.smk)."""
    parts = rel[: -len(".tsv")].split("/")
    if len(parts) == 1:
        return {"exact_ranges": "regularity_ranges", "report": "report_html"}.get(parts[0], parts[0])
    head = parts[0]
    if head == "sweeps":
        return "sweep_chunk" if len(parts) == 3 else "sweep_aggregate"
    if head == "regularity":
        return (
            "regularity_chunk"
            if len(parts) == 3
            else ("regularity_ranges" if parts[1] == "exact_ranges" else "regularity_curve")
        )
    if len(parts) == 3:
        return "alshammari_table2_reading"
    from subdiv.repro.artifacts import REGISTRY

    artifact = REGISTRY.get((head, parts[1]))
    return "alshammari_table2" if parts[1] == "table2" else (artifact.kind if artifact else "?")


def _per_rule_cpu(repo: Path) -> dict[str, list[float]]:
    """CPU seconds per job from Snakemake's ``benchmark:`` files, by rule.  (Snakemake samples a
    job's process tree with psutil every few tenths of a second, so a short job's CPU is
    undercounted: the whole tree's os.wait4 total is the number that adds up.)"""
    out: dict[str, list[float]] = {}
    for tsv in sorted((repo / "logs" / "benchmarks").rglob("*.tsv")):
        lines = tsv.read_text().splitlines()
        if len(lines) < 2:
            continue
        row = dict(zip(lines[0].split("\t"), lines[-1].split("\t")))
        try:
            cpu = float(row.get("cpu_time", "nan"))
        except ValueError:
            continue
        out.setdefault(_rule_of(str(tsv.relative_to(repo / "logs" / "benchmarks"))), []).append(cpu)
    return out


def _per_job_cost(tmp: Path, jobs: int = 10) -> dict:
    """What one job costs Snakemake and the script wrapper, and what our wrapper adds: CPU of a
    clean run of a one-rule Snakefile with ``jobs`` trivial ``script:`` jobs, less that of its
    no-op rerun, per job; once with a bare script, once with one that imports subdiv.repro.script."""
    out = {}
    for name, script in (
        ("bare", "open(snakemake.output[0], 'w').write('x')\n"),
        (
            "subdiv",
            "from subdiv.repro.script import run_job\n\n\n"
            "def body(log):\n    open(snakemake.output[0], 'w').write('x')\n\n\n"
            "run_job(snakemake, body)\n",
        ),
    ):
        wf = tmp / f"one-rule-{name}"
        wf.mkdir()
        (wf / "job.py").write_text(script)
        (wf / "Snakefile").write_text(
            f'rule all:\n    input: expand("out/{{i}}.txt", i=range({jobs}))\n\n\n'
            'rule one:\n    output: "out/{i}.txt"\n    script: "job.py"\n'
        )
        (wf / "src").mkdir()
        cmd = [sys.executable, "-m", "snakemake", "--cores", "2", "--quiet", "all"]
        clean = _counted_run(cmd, wf, tmp)
        noop = _counted_run(cmd, wf, tmp)
        out[name] = {
            "per_job": (clean["cpu"] - noop["cpu"]) / jobs,
            "noop": noop["cpu"],
            "wall": clean["wall"],
            "processes": clean["processes"],
        }
    return out


def section3():
    print("== 3. Whole workflow: snakemake --cores 2 from a clean results/ ==")
    print(load_note())
    tmp = Path(tempfile.mkdtemp(prefix="ternary-bench-"))
    repo = tmp / "repo"
    copy_checkout(ROOT, repo)
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", "--quiet", "all", "all"]
    load_before = os.getloadavg()[0]
    clean = _counted_run(cmd, repo, tmp)
    load_after = os.getloadavg()[0]
    t_clean = clean["wall"]
    if clean["rc"] != 0:
        print(clean["output"][-2000:])
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import subdiv.refine"], cwd=repo, capture_output=True)
    t_import = time.perf_counter() - t0
    trivial = tmp / "trivial"
    trivial.mkdir()
    (trivial / "Snakefile").write_text('rule all:\n    output: "a"\n    shell: "touch a"\n')
    subprocess.run([sys.executable, "-m", "snakemake", "-c1", "-q", "all"], cwd=trivial, capture_output=True)
    t_noop, t_trivial = _startup_comparison(repo, trivial)
    dry: dict[str, list[float]] = {"small": [], "large": []}
    for _ in range(3):  # interleaved, medians of 3
        for scale in dry:
            dry[scale].append(
                _timed_run(
                    [
                        sys.executable,
                        "-m",
                        "snakemake",
                        "-n",
                        "--quiet",
                        "all",
                        "all",
                        "--config",
                        f"sweep_scale={scale}",
                    ],
                    repo,
                )
            )
    dry = {scale: statistics.median(times) for scale, times in dry.items()}
    per_rule = _per_rule_cpu(repo)
    n_jobs = sum(len(v) for v in per_rule.values())
    cost = _per_job_cost(tmp)
    print(
        f"clean rebuild: {t_clean:.1f} s wall, {clean['cpu']:.1f} CPU-s (user + sys of the whole process tree, "
        f"os.wait4), {n_jobs} jobs, {clean['processes']} Python processes; load average {load_before:.2f} before, "
        f"{load_after:.2f} after; 'import subdiv.refine': {t_import:.2f} s"
    )
    rows = sorted(per_rule.items(), key=lambda kv: -sum(kv[1]))
    table(
        ["rule", "jobs", "CPU-s (benchmark: files)", "largest job"],
        [[rule, len(v), f"{sum(v):.2f}", f"{max(v):.2f}"] for rule, v in rows],
    )
    jobs_cpu = sum(sum(v) for v in per_rule.values())
    print(
        f"jobs (benchmark: files, sampled): {jobs_cpu:.1f} CPU-s; Snakemake's own process (parse, DAG, "
        f"scheduling, the in-process mask exports): {clean['main_cpu']:.1f} CPU-s; the rest, "
        f"{clean['cpu'] - jobs_cpu - clean['main_cpu']:.1f} CPU-s, is job start-up and what the sampling misses"
    )
    bare, ours = cost["bare"], cost["subdiv"]
    print(
        f"one-rule Snakefile, 10 trivial script: jobs: {bare['per_job']:.2f} CPU-s per job (Snakemake's script "
        f"wrapper: a new Python process that unpickles the job), {ours['per_job']:.2f} CPU-s with "
        f"subdiv.repro.script imported (numpy, python-flint, the core); its no-op: {bare['noop']:.2f} CPU-s; "
        f"start-up share of this rebuild ~{n_jobs * ours['per_job']:.1f} CPU-s ({n_jobs} jobs)"
    )
    print(
        f"no-op 'snakemake all': {t_noop:.2f} s; no-op of a one-rule Snakefile, same environment: {t_trivial:.2f} s "
        f"(medians of 3, interleaved); this workflow adds {t_noop - t_trivial:.2f} s to Snakemake's own start-up"
    )
    print(
        f"'snakemake -n all' (a no-op dry run at the scale that was built): {dry['small']:.2f} s at sweep_scale=small, "
        f"{dry['large']:.2f} s at sweep_scale=large (medians of 3, interleaved)"
    )
    print(f"modules loaded by the parse path: {_parse_path_imports(repo)}")
    probe, probe_note = slurm_probe()
    print(f"Slurm: {probe_note}")
    print(load_note())
    target("clean rebuild CPU, whole process tree (CPU-s)", clean["cpu"], 40, at_most=True, unit=" CPU-s")
    target(
        f"clean rebuild wall, 2 cores (s; load {load_before:.1f}-{load_after:.1f}: the goal holds on idle cores)",
        t_clean,
        20,
        at_most=True,
        unit=" s",
    )
    target("Slurm probe at every Snakemake start, any profile (s)", probe, 1, at_most=True, unit=" s")
    target("no-op 'snakemake all' / no-op one-rule Snakefile", t_noop / t_trivial, 2, at_most=True)
    for scale in ("small", "large"):
        target(f"'snakemake -n' at sweep_scale={scale} / 5 s", dry[scale] / 5, 1, at_most=True)
    for scale in ("small", "large"):  # Snakemake's own start-up (a one-rule Snakefile) taken out
        target(
            f"('snakemake -n' at sweep_scale={scale} - one-rule no-op) / 5 s",
            max(dry[scale] - t_trivial, 0) / 5,
            1,
            at_most=True,
        )
    target(
        "'snakemake -n' sweep_scale=large / sweep_scale=small (parse independent of grid size)",
        dry["large"] / dry["small"],
        1.5,
        at_most=True,
    )
    if RECORD:
        from rebuild_note import update_readme

        update_readme(
            {
                "date": time.strftime("%Y-%m-%d", time.gmtime()),
                "cores": os.cpu_count(),
                "load_before": round(load_before, 2),
                "load_after": round(load_after, 2),
                "wall": round(t_clean, 1),
                "cpu": round(clean["cpu"], 1),
                "main_cpu": round(clean["main_cpu"], 1),
                "jobs": n_jobs + len(list((repo / "results" / "masks").glob("*.json"))),
                "processes": clean["processes"],
                "python": platform.python_version(),
            }
        )
        print("recorded in benchmarks/rebuild.json; README.md's run-time sentence rewritten from it")
    print()
    shutil.rmtree(tmp, ignore_errors=True)


# ---------------------------------------------------------------- section 4
def _analyse_points_fraction(family, pts, args):
    """The baseline: the same analyse_point with every exact quantity on its Fraction path
    (subdiv._arith.fraction_arithmetic: the code before the integer kernels)."""
    from subdiv._arith import fraction_arithmetic
    from subdiv.repro.sweeps import analyse_point

    with fraction_arithmetic():
        return [analyse_point(family, p["params"], *args) for p in pts]


def _cpu_time(fn) -> float:
    t0 = time.process_time()
    fn()
    return time.process_time() - t0


# 10^2..10^5 points of one family: the alshammari_psi sweep of config/sweeps.yaml with the same range
# (-2..4) and a finer step, 6/(n-1), so the grid has exactly n points (the mix of psi0 values, hence of
# C^k certificates, is the same at every size; only the denominators grow)
_LINEAR_SWEEP = "alshammari_psi"
_BIG_POINTS = 100_000
_BIG_CHUNK = 5_000  # grid points per chunk job in the 10^5-point run: 20 jobs, 10 per core


def _fine_spec(spec: dict, points: int) -> dict:
    axis = next(iter(spec["grid"]))
    lo, hi = (spec["grid"][axis][k] for k in ("from", "to"))
    from subdiv.rational import parse_rational

    width = parse_rational(hi) - parse_rational(lo)
    step = width / (points - 1)
    return {**spec, "grid": {axis: {"from": lo, "to": hi, "step": f"{step.numerator}/{step.denominator}"}}}


def _run_chunk_cpu(spec: dict, points: int, test_data: dict) -> tuple[float, int]:
    """CPU seconds of subdiv.repro.sweeps.run_chunk over a whole ``points``-point grid (one chunk),
    and the number of CSV rows it wrote."""
    from subdiv.repro.sweeps import Grid, run_chunk

    assert Grid(_LINEAR_SWEEP, spec).size == points
    out = []
    secs = _cpu_time(lambda: out.append(run_chunk(_LINEAR_SWEEP, spec, 0, points, 1, test_data)))
    return secs, out[0].count("\n") - 1


def _tree_rss(root_pid: int) -> int:
    """Bytes resident in ``root_pid`` and all its descendants right now (from /proc)."""
    parent, rss = {}, {}
    page = os.sysconf("SC_PAGE_SIZE")
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", encoding="ascii", errors="replace") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parent[int(entry)] = int(fields[1])
        rss[int(entry)] = int(fields[21]) * page
    total, todo = 0, [root_pid]
    children: dict[int, list[int]] = {}
    for pid, ppid in parent.items():
        children.setdefault(ppid, []).append(pid)
    while todo:
        pid = todo.pop()
        total += rss.get(pid, 0)
        todo += children.get(pid, [])
    return total


def _measured_run(cmd, cwd, env) -> dict:
    """Run ``cmd``; wall time, CPU and peak RSS of its whole process tree: ``maxrss`` is the largest
    single process (os.wait4: the max over the child and every descendant it waited for), ``tree_rss``
    the largest sum over the live tree, sampled every 0.2 s from /proc."""
    import threading

    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    peak, done = [0], threading.Event()

    def sample():
        while not done.wait(0.2):
            peak[0] = max(peak[0], _tree_rss(proc.pid))

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    output = proc.stdout.read().decode(errors="replace")
    _, status, ru = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    done.set()
    sampler.join()
    return {
        "pid": proc.pid,
        "wall": wall,
        "cpu": ru.ru_utime + ru.ru_stime,
        "maxrss": ru.ru_maxrss * 1024,
        "tree_rss": peak[0],
        "rc": proc.returncode,
        "output": output,
    }


def _workflow_sweep(cfg: dict, points: int = _BIG_POINTS, chunk_size: int = _BIG_CHUNK) -> dict:
    """An exact sweep through the real workflow: a copy of the repository whose config/sweeps.yaml
    holds only ``alshammari_psi`` with a ``points``-point grid (10^5: the workflow's budget of all
    sweeps together) and ``chunk_size``, ``snakemake --cores 2 results/sweeps/alshammari_psi.csv``
    with ``sweeps_enabled`` restricted to it."""
    import yaml

    tmp = Path(tempfile.mkdtemp(prefix="ternary-bench-sweep-"))
    repo = tmp / "repo"
    try:
        copy_checkout(ROOT, repo)
        spec = _fine_spec(cfg["sweeps"][_LINEAR_SWEEP], points)
        sweeps = {k: v for k, v in cfg.items() if k != "sweeps"}
        sweeps.update(chunk_size=chunk_size, sweeps={_LINEAR_SWEEP: spec})
        (repo / "config" / "sweeps.yaml").write_text(yaml.safe_dump(sweeps, sort_keys=False))
        env = {**os.environ, "PYTHONPATH": str(repo / "src")}
        target_csv = f"results/sweeps/{_LINEAR_SWEEP}.csv"
        # an explicit sweep_chunk_size: at the default scale a sweep is otherwise one job
        cmd = [
            sys.executable,
            "-m",
            "snakemake",
            target_csv,
            "--cores",
            "2",
            "--config",
            f"sweeps_enabled=[{_LINEAR_SWEEP}]",
            f"sweep_chunk_size={chunk_size}",
            "--quiet",
            "all",
        ]
        run = _measured_run(cmd, repo, env)
        csv_path = repo / target_csv
        run["rows"] = csv_path.read_text().count("\n") - 1 if csv_path.exists() else 0
        bodies = {}
        for log in (repo / "logs" / "sweeps").rglob("*.log"):
            m = re.search(r"done in ([0-9.]+) s", log.read_text())
            if m:
                bodies[str(log.relative_to(repo / "logs"))] = float(m.group(1))
        run["chunk_jobs"] = -(-points // chunk_size)
        run["all_bodies"] = sum(bodies.values())
        run["jobs"] = len(bodies)
        run["step"] = spec["grid"]["psi0"]["step"]
        return run
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _median_wall(cmd, repeat: int) -> float:
    """Median wall time of ``cmd`` (raises CalledProcessError / TimeoutExpired if a run fails or hangs)."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run(cmd, capture_output=True, cwd=tempfile.gettempdir(), check=True, timeout=60)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def slurm_job_overhead() -> tuple[float | None, float | None, str]:
    """Seconds one Slurm job adds over running its command locally, on the local Slurm: median of 5
    ``srun -N1 -n1 true`` and of 3 ``sbatch --wait --wrap true`` (the Snakemake executor submits with
    sbatch and then polls for the end) minus the median of 5 local ``true``.  Returns (the sbatch
    overhead, the srun overhead, a description), or (None, None, why) without a working Slurm."""
    if shutil.which("srun") is None or shutil.which("sbatch") is None:
        return None, None, "no Slurm client tools on PATH"
    try:
        ok = subprocess.run(["sinfo", "-h", "-o", "%a"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return None, None, "sinfo does not answer"
    if ok.returncode != 0 or "up" not in ok.stdout:
        return None, None, "no Slurm controller answers or no partition is up (bash .ci/slurm-up starts one)"
    local = _median_wall(["true"], 5)
    try:
        srun = _median_wall(["srun", "-N1", "-n1", "true"], 5) - local
        sbatch = _median_wall(["sbatch", "--wait", "-Q", "-o", "/dev/null", "--wrap", "true"], 3) - local
    except (OSError, subprocess.SubprocessError) as err:
        return None, None, f"a test job on the local Slurm failed or hung ({type(err).__name__})"
    return (
        max(sbatch, 0.0),
        max(srun, 0.0),
        (
            f"local Slurm (single node, idle queue), over a local 'true' ({local * 1e3:.1f} ms): 'srun -N1 -n1 true' "
            f"adds {srun:.3f} s (median of 5), 'sbatch --wait --wrap true' {sbatch:.3f} s (median of 3; most of it is "
            "the submit-then-poll cycle, as the Snakemake executor also submits and polls)"
        ),
    )


def _slurm_grouping() -> tuple[int, int]:
    """Sweep chunks per Slurm job (group-components sweeps=N) and CPUs per chunk, from the profile."""
    import yaml

    prof = yaml.safe_load((ROOT / "workflow" / "profiles" / "slurm" / "config.yaml").read_text())
    group = 1
    for item in prof.get("group-components", []):
        name, _, n = str(item).partition("=")
        if name.strip() == "sweeps":
            group = int(n)
    return group, int(prof.get("default-resources", {}).get("cpus_per_task", 1))


def _linear_and_cluster(cfg: dict) -> None:
    """Section 4, second part: seconds per point from 10^2 to 10^5 points, the 10^5-point workflow run,
    and the projection of 10^6 points on a 100-core Slurm cluster."""
    from subdiv.repro.validate import MAX_CHUNK_JOBS, MAX_SWEEP_POINTS

    base = cfg["sweeps"][_LINEAR_SWEEP]
    print()
    print(
        f"-- seconds per point, 10^2 to 10^5 points ({_LINEAR_SWEEP}: psi0 from {base['grid']['psi0']['from']} to "
        f"{base['grid']['psi0']['to']}, step 6/(n-1); every quantity of its compute list) --"
    )
    print(
        "10^2-10^4: subdiv.repro.sweeps.run_chunk over the whole grid in this process (CPU time, one pass);"
    )
    print(
        f"10^5: the real workflow in a copy of the repository, 'snakemake --cores 2 results/sweeps/{_LINEAR_SWEEP}.csv',"
    )
    print(
        f"chunk_size {_BIG_CHUNK} ({-(-_BIG_POINTS // _BIG_CHUNK)} chunk jobs + the aggregate and its plot), CPU of the whole "
        "process tree (Snakemake, every job's start-up, chunks, aggregate), less that of the same DAG on 20 points."
    )
    print(load_note())
    rows, per_point = [], {}
    _run_chunk_cpu(_fine_spec(base, 100), 100, cfg["test_data"])  # warm-up (imports, caches)
    for n in (100, 1_000, 10_000):
        secs, n_rows = _run_chunk_cpu(_fine_spec(base, n), n, cfg["test_data"])
        per_point[n] = secs / n
        rows.append([f"{n:,}", "run_chunk, 1 chunk", f"{secs:.2f}", f"{secs / n * 1e6:.0f}", f"{n_rows:,}"])
    big = _workflow_sweep(cfg)
    # the same DAG (20 chunk jobs and the aggregate) on a 20-point grid: the workflow's fixed cost
    fixed = _workflow_sweep(cfg, big["chunk_jobs"], 1)
    for run in (big, fixed):
        if run["rc"] != 0:
            print(f"snakemake failed (exit {run['rc']}):\n{run['output'][-2000:]}")
    ok_rows = big["rc"] == 0 and big["rows"] == _BIG_POINTS and fixed["rc"] == 0
    n_fixed = big["chunk_jobs"]
    # marginal cost per point in the workflow: (CPU of the 10^5-point run - CPU of the same DAG on 20 points)
    per_point[_BIG_POINTS] = (
        (big["cpu"] - fixed["cpu"]) / (_BIG_POINTS - n_fixed) if ok_rows else float("inf")
    )
    all_in_pp = big["cpu"] / _BIG_POINTS
    pure_pp = per_point[10_000]  # run_chunk's own CPU per point, largest in-process size
    rows.append(
        [
            f"{n_fixed}",
            f"workflow, {fixed['chunk_jobs']} chunks, --cores 2 (fixed cost)",
            f"{fixed['cpu']:.2f}",
            f"({fixed['cpu'] / n_fixed * 1e6:.0f})",
            f"{fixed['rows']:,}",
        ]
    )
    rows.append(
        [
            f"{_BIG_POINTS:,}",
            f"workflow, {big['chunk_jobs']} chunks, --cores 2",
            f"{big['cpu']:.2f}",
            f"{per_point[_BIG_POINTS] * 1e6:.0f} ({all_in_pp * 1e6:.0f} all included)",
            f"{big['rows']:,}",
        ]
    )
    table(["points", "how", "CPU s", "µs per point", "CSV rows"], rows)
    print(
        f"10^5 row: µs per point = (CPU of the 10^5-point run - CPU of the same {big['chunk_jobs']}-chunk DAG on "
        f"{n_fixed} points) / {_BIG_POINTS - n_fixed:,}; all included: its CPU / 10^5 (the fixed cost spread over the "
        f"points: it shrinks with larger chunks and grows with more jobs, whatever the per-point cost)"
    )
    print(
        f"10^5-point run: wall {big['wall']:.1f} s, CPU {big['cpu']:.1f} s (whole tree); peak RSS: largest process "
        f"{big['maxrss'] / 2**20:.0f} MiB, whole tree {big['tree_rss'] / 2**20:.0f} MiB (sum, sampled every 0.2 s); "
        f"CSV rows {big['rows']:,} (expected {_BIG_POINTS:,}); grid step {big['step']}; the {big['jobs']} job bodies "
        f"took {big['all_bodies']:.1f} s wall clock in all (job logs: more than the CPU when they waited for a core)"
    )
    # what the workflow adds to run_chunk's per-point work: Snakemake's parse and scheduling, each job's
    # process start-up and imports, the aggregate and its plot; spread over the jobs of the run
    start_cpu = fixed["cpu"] / max(fixed["jobs"], 1) if fixed["rc"] == 0 else 0.0
    print(
        f"workflow cost per job, locally: CPU of the {n_fixed}-point run / its {fixed['jobs']} jobs = {start_cpu:.2f} "
        "CPU s (Snakemake's parse and scheduling, each job's process start-up and imports, the aggregate)"
    )
    print(load_note())
    print(
        f"per-point cost at 10^5 all included / at 10^2 (run_chunk): {all_in_pp / per_point[100]:.2f}x (information: "
        "includes the fixed cost, see above)"
    )
    target(
        "per-point cost at 10^5 (workflow, marginal) / at 10^2 (run_chunk) [linear: constant per point]"
        f"{'' if ok_rows else ' (RUN FAILED OR ROWS MISSING)'}",
        per_point[_BIG_POINTS] / per_point[100],
        1.5,
        at_most=True,
    )
    target(
        "per-point cost at 10^4 / at 10^2 (run_chunk, same code)",
        per_point[10_000] / per_point[100],
        1.5,
        at_most=True,
    )
    target(
        f"10^5-point sweep wall time / 120 s{'' if ok_rows else ' (RUN FAILED OR ROWS MISSING)'}",
        big["wall"] / 120 if ok_rows else float("inf"),
        1,
        at_most=True,
    )
    target("peak RSS of the whole process tree / 2 GiB", big["tree_rss"] / 2**30, 1, at_most=True)

    print()
    print("-- projected time of 10^6 points on a 100-core Slurm cluster --")
    overhead, srun_overhead, note = slurm_job_overhead()
    print(note)
    points, cores = 1_000_000, 100
    chunk = int(cfg["chunk_size"])
    group, cpus = _slurm_grouping()
    chunk_jobs = -(-points // chunk)
    slurm_jobs = -(-chunk_jobs // group)
    at_once = max(cores // (group * cpus), 1)
    waves = -(-slurm_jobs // at_once)
    print(
        f"chunk_size {chunk} (config/sweeps.yaml), {group} chunks per Slurm job at {cpus} CPU each "
        f"(workflow/profiles/slurm group-components): {chunk_jobs:,} chunk jobs in {slurm_jobs:,} Slurm jobs, "
        f"{at_once} at a time on {cores} cores: {waves:,} waves"
    )
    if overhead is None:
        print(
            "no Slurm overhead measured (see above): the projection counts 0 s per Slurm job, so it is a lower bound"
        )
        overhead = srun_overhead = 0.0
    all_in = all_in_pp if ok_rows else pure_pp
    t1 = points * all_in / cores + waves * overhead
    print(
        f"T = points x per-point cost / cores + waves x per-job overhead = {points:,} x {all_in * 1e6:.0f} µs "
        f"(10^5 run, all included) / {cores} + {waves:,} x {overhead:.2f} s (sbatch) = "
        f"{points * all_in / cores:.0f} + {waves * overhead:.0f} = {t1:.0f} s ({t1 / 60:.1f} min); with srun's "
        f"{srun_overhead:.3f} s: {points * all_in / cores + waves * srun_overhead:.0f} s"
    )
    t2 = points * pure_pp / cores + chunk_jobs * start_cpu / cores + waves * overhead
    print(
        f"with chunk_size {chunk} each chunk job also pays the workflow cost per job measured above: T = "
        f"{points:,} x {pure_pp * 1e6:.0f} µs / {cores} + {chunk_jobs:,} x {start_cpu:.2f} s / {cores} + {waves:,} x "
        f"{overhead:.2f} s = {points * pure_pp / cores:.0f} + {chunk_jobs * start_cpu / cores:.0f} + "
        f"{waves * overhead:.0f} = {t2:.0f} s ({t2 / 60:.1f} min)"
    )
    print(
        "assumptions: per-point cost constant (linear, above) and the same on the cluster's cores; one Slurm "
        "overhead per wave (the jobs of a wave start together, no queue of other users); no shared-filesystem "
        "latency (latency-wait); the Snakemake start inside each Slurm job is not counted separately.  "
        f"10^6 points at chunk_size {chunk} are over the workflow's parse-time budgets ({MAX_SWEEP_POINTS:,} sweep "
        f"points, {MAX_CHUNK_JOBS:,} chunk jobs): such a run needs both raised (or a larger chunk_size)."
    )


def section4():
    import yaml

    from subdiv.repro.sweeps import analyse_point, sweep_points

    print(
        "== 4. Sweep throughput (points per second in one sweep job): fast exact path vs the Fraction path; seconds "
        "per point from 10^2 to 10^5 points, a 10^5-point workflow run, 10^6 points on Slurm projected =="
    )
    print("CPU time of this process (time.process_time): on a shared machine wall-clock time also counts the")
    print(
        "time spent waiting for a core.  Fast path: median of 3 passes after one warm-up pass; Fraction path"
    )
    print("(subdiv._arith.fraction_arithmetic, the code before the integer kernels): one pass.")
    print(load_note())
    cfg = yaml.safe_load((ROOT / "config" / "sweeps.yaml").read_text())
    rows, ratios = [], []
    cases = [(name, 1, 40) for name in cfg["sweeps"]] + [
        ("alshammari_psi", 4, None),
        ("alshammari_psi", 16, None),
    ]
    for name, scale, limit in cases:
        spec = cfg["sweeps"][name]
        pts = sweep_points(name, spec, scale)[:limit]
        args = (spec["compute"], cfg["test_data"], spec.get("max_L", 4))

        def fast():
            return [analyse_point(spec["family"], p["params"], *args) for p in pts]

        fast()
        t_fast = statistics.median(_cpu_time(fast) for _ in range(3))
        if scale == 1:
            slow_rows = []
            t_slow = _cpu_time(lambda: slow_rows.extend(_analyse_points_fraction(spec["family"], pts, args)))
            same = fast() == slow_rows
            ratios.append((name, t_slow / t_fast, same))
            slow_cols = [f"{t_slow:.2f}", f"{len(pts) / t_slow:.1f}", f"{t_slow / t_fast:.1f}x", str(same)]
        else:
            slow_cols = ["-", "-", "-", "-"]
        if name == "alshammari_psi":
            data = np.asarray([float(v) for v in cfg["test_data"]["convex"]["values"]])

            def floats():
                for p in pts:
                    out = refine(alshammari_rules(p["params"]["psi0"]), Sequence(data, 0), 3)
                    bool(np.all(np.diff(out.values, 2) >= -1e-12))

            t_float = _cpu_time(floats)
            float_cols = [f"{t_float:.3f}", f"{len(pts) / t_float:.0f}"]
        else:
            float_cols = ["-", "-"]
        rows.append(
            [
                f"{name} (scale {scale})",
                len(pts),
                f"{t_fast:.3f}",
                f"{len(pts) / t_fast:.0f}",
                *slow_cols,
                *float_cols,
            ]
        )
    table(
        [
            "sweep",
            "points",
            "exact CPU s",
            "exact points/s",
            "Fraction path CPU s",
            "Fraction points/s",
            "Fraction/exact",
            "same rows",
            "float CPU s",
            "float points/s",
        ],
        rows,
    )
    print(load_note())
    for name, ratio, same in ratios:
        target(
            f"exact analysis, Fraction path / fast path ({name}{'' if same else ', ROWS DIFFER'})",
            ratio if same else 0.0,
            25,
        )
    _linear_and_cluster(cfg)
    print()


# ---------------------------------------------------------------- section 5
def section5():
    print("== 5. Scaling with the level k (1000 float64 points, R_A 5/7) ==")
    mask = alshammari_rules(Fraction(5, 7))
    x = Sequence(np.random.default_rng(2).standard_normal(1000), 0)
    rows = []
    prev = None
    for k in range(1, 10):
        t_ref = median_time(lambda: refine(mask, x, k), 3)
        t_lim = median_time(lambda: limit_values(mask, x, k), 3)
        tracemalloc.start()
        out = limit_values(mask, x, k)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        out_bytes = out.values.nbytes
        rows.append(
            [
                k,
                len(out),
                f"{t_ref * 1e3:.2f}",
                f"{t_lim * 1e3:.2f}",
                "-" if prev is None else f"{t_lim / prev:.2f}",
                f"{peak / 2**20:.1f}",
                f"{peak / out_bytes:.1f}",
            ]
        )
        prev = t_lim
    table(["k", "points", "refine ms", "limit ms", "limit t(k)/t(k-1)", "peak MiB", "peak/output"], rows)


# ---------------------------------------------------------------- section 6
def section6():
    from subdiv.families import a_tilde, deslauriers_dubuc, four_point_ternary
    from subdiv.regularity import regularity_bounds
    from subdiv.repro.regularity_curves import curve_points, evaluate
    from subdiv.smoothness import certify_smoothness

    print("== 6. Hölder regularity from the joint spectral radius (subdiv.regularity) ==")
    cases = [
        ("R_A psi0 = 5/7", alshammari_rules(Fraction(5, 7))),
        ("R_A psi0 = 2/3", alshammari_rules(Fraction(2, 3))),
        ("a_tilde (Pitolli Sect. 3)", a_tilde()),
        ("4-point (5.5) mu = 1/11", four_point_ternary(Fraction(1, 11))),
        ("DD 6-point binary", deslauriers_dubuc(6, 2)),
    ]
    rows = []
    for name, mask in cases:
        reg = regularity_bounds(mask)
        t_reg = median_time(lambda: regularity_bounds(mask), 3)
        t_cert = median_time(lambda: certify_smoothness(mask, max_L=14), 1, 0)
        cert = certify_smoothness(mask, max_L=14)
        gap = reg.alpha_upper - reg.alpha_lower
        ok = t_reg <= 2 and gap <= 1e-6
        rows.append(
            [
                name,
                f"{reg.alpha_lower:.9f}",
                f"{gap:.1e}",
                reg.exact or "-",
                f"{t_reg * 1e3:.2f}",
                f"C^{cert.certified_k} (L={cert.L})",
                f"{t_cert * 1e3:.2f}",
                f"{t_cert / t_reg:.1f}",
                "met" if ok else "not met",
            ]
        )
    table(
        [
            "mask",
            "alpha >=",
            "gap",
            "exact",
            "JSR ms",
            "norm test max_L=14",
            "norm ms",
            "norm/JSR",
            "gap <= 1e-6 in <= 2 s",
        ],
        rows,
    )
    t0 = time.perf_counter()
    cold = subprocess.run(
        [
            sys.executable,
            "-m",
            "subdiv.cli",
            "regularity",
            "--family",
            "alshammari",
            "--param",
            "psi0=5/7",
            "--json",
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    t_cold = time.perf_counter() - t0
    print(
        f"cold CLI call (new process, imports included), psi0 = 5/7: {t_cold:.2f} s (target <= 2 s: "
        f"{'met' if t_cold <= 2 and cold.returncode == 0 else 'not met'})"
    )
    rows = []
    for curve in ("alshammari", "a_gamma_n_N3"):
        values = curve_points(curve, 500)
        t0 = time.perf_counter()
        for v in values[:50]:
            evaluate(curve, v)
        t50 = time.perf_counter() - t0
        t0 = time.perf_counter()
        closed = sum(evaluate(curve, v)[1].closed for v in values)
        t500 = time.perf_counter() - t0
        rows.append([curve, f"{t50 * 10:.2f}", f"{t500:.2f}", f"{t500 / 500 * 1e3:.1f}", f"{closed}/500"])
    table(
        [
            "curve",
            "500 points projected from 50 (s)",
            "500 points measured (s)",
            "ms/point",
            "polytopes closed",
        ],
        rows,
    )


def summary():
    if SUMMARY:
        print("== Targets (ratios measured side by side in this run) ==")
        print(load_note())
        table(["target", "ratio", "goal", "verdict"], SUMMARY)


SECTION_TITLES = {
    "1": "one refinement step, float64: subdiv vs scipy.signal.upfirdn, idle and with a busy process",
    "2": "Table 2: adaptive supremum vs plain mpmath on the same points",
    "3": "whole workflow: clean run, no-op, dry runs, Slurm start-up probe",
    "4": "sweeps: fast exact path vs the Fraction path; seconds per point 10^2..10^5; a 10^5-point run; 10^6 on Slurm projected",
    "5": "scaling with the level k",
    "6": "Hölder regularity from the joint spectral radius",
}


def main(argv):
    global MARKDOWN, RECORD
    sections = {"1": section1, "2": section2, "3": section3, "4": section4, "5": section5, "6": section6}
    if "-h" in argv or "--help" in argv:
        print("usage: python benchmarks/run.py [SECTION ...] [--markdown]\n\nsections (default: all):")
        for key, title in SECTION_TITLES.items():
            print(f"  {key}  {title}")
        print("  --markdown  print tables as Markdown (benchmarks/README.md is made from this output)")
        print("  --record    with section 3: write benchmarks/rebuild.json and README.md's run-time sentence")
        return
    unknown = [a for a in argv if a not in ("--markdown", "--record") and a not in sections]
    if unknown:
        sys.exit(f"error: unknown section {unknown[0]!r}: choose from {', '.join(sections)} (or --help)")
    MARKDOWN = "--markdown" in argv
    RECORD = "--record" in argv
    chosen = [a for a in argv if a not in ("--markdown", "--record")] or list(sections)
    machine()
    for key in chosen:
        sections[key]()
    summary()


if __name__ == "__main__":
    main(sys.argv[1:])
