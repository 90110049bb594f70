"""The ``dialoguestl`` command: a thin interface over the layers; every error is one line."""

from __future__ import annotations

import argparse
import errno
import json
import os
import sys
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from dialoguestl import __version__, rl, stl, threads
from dialoguestl.domain import DomainError, check_task, load_benchmark, load_demo, load_domain
from dialoguestl.domain.files import read_json
from dialoguestl.domain.files import short as _short

# The layers' input errors, said in one line. Looked up among the modules loaded so far:
# the language models and the learners are imported only by the commands that use them
# (so that ``dialoguestl --help`` or ``formula`` start at once), and an error of a layer
# that was never imported cannot have happened.
USER_ERRORS = {
    "dialoguestl.workers": "ClusterError",
    "dialoguestl.stl.semantics": "SignalError",
    "dialoguestl.domain.base": ("DomainError", "DemoError"),
    "dialoguestl.domain.benchmark": "BenchmarkError",
    "dialoguestl.domain.paper.world": "WorldError",
    "dialoguestl.domain.world.world": "WorldError",
    "dialoguestl.nl.normalize": "InputError",
    "dialoguestl.dialogue.session": "SessionError",
    "dialoguestl.dialogue.users": "AnswerError",
    "dialoguestl.threads": "ThreadsError",
    "dialoguestl.rl.sweep": "SweepError",
    "dialoguestl.web.store": "StoreError",
}

RAY_HELP = ("send the work to a Ray cluster as tasks: auto (the one started on this machine with `ray start`), "
            "its address (HOST:PORT or ray://HOST:PORT), or local (a new one here); needs the extra: "
            "pip install -e '.[ray]'")


class UsageError(Exception):
    """Bad input named for the user: a file, a field, a value."""


def _output(path: str, option: str, suffixes: tuple[str, ...]) -> Path:
    """An output file, checked before any work is done: its name ends in one of
    ``suffixes``, its folder exists and may be written, its name is not too long."""
    out = Path(path)
    shown = _short(path)
    if out.suffix.lower() not in suffixes:
        raise UsageError(f"{option} {shown!r}: give a file name ending in {' or '.join(suffixes)}")
    folder = out.parent
    if not folder.is_dir():
        raise UsageError(f"{option} {shown!r}: the folder {_short(folder)!r} does not exist")
    if len(out.name.encode()) > os.pathconf(folder, "PC_NAME_MAX"):
        raise UsageError(f"{option} {shown!r}: the file name is too long")
    if out.is_dir():
        raise UsageError(f"{option} {shown!r} is a folder")
    if not os.access(folder, os.W_OK):
        raise UsageError(f"{option} {shown!r}: the folder {_short(folder)!r} may not be written")
    existed = out.exists()
    try:  # a folder may pass every check and still take no new file (/proc)
        with open(out, "ab"):
            pass
    except OSError as error:
        raise UsageError(f"{option} {shown!r} cannot be written: {error.strerror or error}") from None
    if not existed:
        out.unlink()
    return out


@contextmanager
def _writing(path: Path, option: str):
    """Writing an output file that passed :func:`_output`: a failure the checks could not
    foresee (a folder such as /proc that takes no new files, a full disk) in one line."""
    try:
        yield
    except OSError as error:
        raise UsageError(f"{option} {_short(path)!r} cannot be written: {error.strerror or error}") from None


def _count(low: int, high: int):
    """An argparse type: a whole number in [low, high], named in the error."""

    def read(text: str) -> int:
        if not text.strip().isascii() or not text.strip().lstrip("-").isdigit() or len(text.strip()) > 12:
            raise argparse.ArgumentTypeError(f"expected a whole number, not {text[:20]!r}")
        value = int(text)
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"must be between {low:,} and {high:,}, not {value:,}")
        return value

    return read


def _text(value: str) -> str:
    """An argparse type: a file or a name, never empty (an empty one would be read as none given)."""
    if not value.strip():
        raise argparse.ArgumentTypeError("expected a file or a name, not an empty text")
    return value


class _Parser(argparse.ArgumentParser):
    """argparse, with its errors in one line (the usage is one ``--help`` away)."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: {message} (see {self.prog} --help)\n")


def _formula_command(args: argparse.Namespace) -> int:
    formula = stl.parse(args.formula)
    report: dict = {"formula": str(formula), "canonical": str(stl.canonical(formula))}
    report["parameters"] = [p.name for p in stl.parameters(formula)]
    phrases: dict = {}
    signals = None
    if args.demo and args.signals:
        raise UsageError("formula: give --demo or --signals, not both")
    if args.demo:
        domain = load_domain(args.world or "paper", Path.cwd())
        trace = domain.replay(load_demo(args.demo), _overrides(args.state))
        signals = domain.signals(trace, formula)
        phrases = domain.phrases(formula)
    elif args.world:
        phrases = load_domain(args.world, Path.cwd()).phrases(formula)
    if args.signals:
        data = read_json(args.signals, "signals", UsageError)
        if not isinstance(data, dict) or not isinstance(data.get("signals"), dict):
            raise UsageError(f"signals file {args.signals!r} needs an object field 'signals' (atom -> samples)")
        signals = data["signals"]
        for atom, samples in signals.items():
            if not isinstance(samples, list) or any(isinstance(sample, (list, dict)) for sample in samples):
                raise UsageError(f"signals file {_short(args.signals)!r}: signal {_short(atom)!r} must be a list of "
                                 "samples, one per step")
        phrases = data.get("phrases", {})
        if not isinstance(phrases, dict) or not all(isinstance(v, str) for v in phrases.values()):
            raise UsageError(f"signals file {args.signals!r}: field 'phrases' must be an object of atom -> English text")
    report["english"] = stl.to_english(formula, phrases)
    rho = None
    if signals is not None:
        rho = stl.robustness(formula, signals)
        report["robustness"] = [None if not np.isfinite(v) else float(v) for v in rho]
        report["robustness_at_0"] = float(rho[0])
        report["satisfied"] = stl.satisfies(formula, signals)
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    print(f"formula     {report['formula']}")
    print(f"canonical   {report['canonical']}")
    if report["parameters"]:
        print(f"parameters  {', '.join(report['parameters'])}")
    print(f"english     {report['english']}")
    if rho is not None:
        steps = " ".join(f"{v:g}" for v in rho)
        print(f"robustness  {steps}")
        print(f"satisfied   {'yes' if report['satisfied'] else 'no'} (robustness {report['robustness_at_0']:g} at t=0)")
    return 0


def _concrete(text: str, command: str) -> stl.Formula:
    """A formula with numbers for all its bounds and arguments: what can be planned or learned."""
    formula = stl.parse(text)
    unbound = [p.name for p in stl.parameters(formula)]
    if unbound:
        raise UsageError(f"{command}: the formula has parameters ({', '.join(unbound)}); give a number for each, "
                         "e.g. F[0,10](...)")
    return formula


def _overrides(pairs: list[str]) -> dict[str, str]:
    overrides = {}
    for pair in pairs or []:
        key, sep, value = pair.partition("=")
        if not sep or not key or not value:
            raise UsageError(f"--state {pair!r}: expected SETTING=VALUE, e.g. fire=on")
        overrides[key.strip()] = value.strip()
    return overrides


def _check_command(args: argparse.Namespace) -> int:
    benchmark = load_benchmark(args.benchmark)
    checks = [check_task(benchmark.domain, task) for task in benchmark.tasks]
    width = max(len(check.task.id) for check in checks)
    print(f"{'task':<{width}}  {'type':<11}  result  target")
    for check in checks:
        print(f"{check.task.id:<{width}}  {check.task.type:<11}  {'OK' if check.ok else 'FAIL':<6}  {check.task.target}")
        for problem in check.problems:
            print(f"{'':<{width}}  {'':<11}  - {problem}")
    failed = sum(not check.ok for check in checks)
    print(f"{len(checks)} tasks: {len(checks) - failed} OK, {failed} FAIL")
    return 1 if failed else 0


def _world_command(args: argparse.Namespace) -> int:
    domain = load_domain(args.world, Path.cwd())
    description = getattr(domain, "description", None)
    if args.json:
        if description is None:
            raise UsageError(f"world {args.world!r} is not in the world-file format (docs/world-format.md)")
        print(json.dumps(description, indent=1, ensure_ascii=False))
        return 0
    timing = "untimed: no time limits" if domain.untimed else "timed: one action is one second of a time limit"
    print(f"world       {domain.name} ({timing})")
    for type_name, values in domain.values.items():
        if all(value.words for value in values):
            print(f"{type_name:<11} {', '.join(value.english for value in values)}")
    print(f"atoms       {', '.join(domain.atom_specs)}")
    print(f"actions     {' '.join(domain.actions)}")
    settings = "; ".join(f"{name}={'|'.join(words)}" for name, words in domain.settings.items())
    print(f"settings    {settings or 'none'}")
    for line in getattr(domain, "physics", list)():
        print(line)
    for warning in getattr(domain, "warnings", ()):
        print(f"warning     {warning}")
    print(domain.ascii_art([domain.initial_state()]))
    return 0


def _render_command(args: argparse.Namespace) -> int:
    if not args.output and not args.ascii:
        raise UsageError("render: give -o OUT.png, or --ascii for the terminal")
    output = _output(args.output, "render -o", (".png",)) if args.output else None
    domain = load_domain(args.world or "paper", Path.cwd())
    demo = load_demo(args.demo) if args.demo else []
    trace = domain.replay(demo, _overrides(args.state))
    if args.ascii:
        print(domain.ascii_art(trace))
    if output:
        with _writing(output, "render -o"):
            domain.picture(trace).save(output)
        if not args.ascii:
            print(f"wrote {args.output}")
    return 0


def _parse_command(args: argparse.Namespace) -> int:
    from dataclasses import asdict

    from dialoguestl.nl import language_for
    from dialoguestl.nl.trace import tracing

    domain = load_domain(args.world or "paper", Path.cwd())
    language = language_for(domain)  # (loaded before the trace begins: it traces only the sentence)
    with tracing() as steps:
        result = language.understand(args.sentence)
    if args.json:
        print(json.dumps(result.to_json() | ({"trace": [asdict(step) for step in steps]} if args.trace else {}),
                         indent=2))
        return 0
    if args.trace:
        for step in steps:
            print(f"pass        {step}")
    print(f"sentence    {result.sentence}")
    for correction in result.corrections:
        print(f"spelling    {correction.typed!r} -> {correction.meant!r}")
    print(f"normalized  {result.normalized}")
    for clause in result.clauses:
        marks = " ".join(filter(None, ["negated" if clause.negated else "", *clause.adverbs, "first" if clause.first else "",
                                       "kept" if clause.persists else ""]))
        runner_up = ", ".join(f"{a.text} {a.probability:.2f}" for a in clause.atoms[1:3])
        print(f"clause {clause.index}    {clause.text!r} -> {clause.top.text} {clause.top.probability:.2f}"
              f"{'  [' + marks + ']' if marks else ''}  (then {runner_up})")
        for slot in clause.slots:
            if slot.question:
                print(f"            ask: {slot.question}")
        if clause.unclear:
            print(f"            ask: I don't understand {clause.text!r}. Could you say it another way?")
    for k in result.connectives:
        how = "certain" if k.certain else f"confidence {k.confidence:.2f}"
        print(f"connective  {k.text!r}: {k.kind} ({k.operator}) between clause {k.first} and clause {k.second}, {how}")
    for adverb in result.adverbs:
        print(f"adverb      {adverb.text!r}: {adverb.operator}{' with negation' if adverb.negates else ''}")
    for time in result.times:
        where = f"clause {time.clause}" if time.clause is not None else "the task"
        print(f"time        {time.text!r}: {time.kind} {time.seconds} seconds ({where})")
    pairs = ", ".join(f"{a} before {b}" for a, b in result.order) or ("any" if result.any_order else "none")
    print(f"order       {pairs}{'' if result.order_known else ' (to be asked)'}")
    if result.filler:
        print(f"filler      {', '.join(map(repr, result.filler))}")
    return 0


def _user(spec: str, domain, overrides):
    from dialoguestl.dialogue import OracleUser, ScriptedUser, TerminalUser

    kind, _, rest = spec.partition(":")
    if kind == "terminal" and not rest:
        return TerminalUser()
    if kind == "scripted" and rest:
        return ScriptedUser.from_file(rest)
    if kind == "oracle" and rest:
        target = stl.parse(rest)
        try:
            domain.signals([domain.initial_state(overrides)], target)  # every atom must be the world's
        except DomainError as error:
            raise UsageError(f"--user oracle: {error}") from None
        return OracleUser(target, domain, overrides)
    raise UsageError(f"--user {spec!r}: expected terminal, scripted:FILE or oracle:FORMULA")


def _learn_command(args: argparse.Namespace) -> int:
    from dialoguestl.dialogue import AnswerError, Session, SessionError

    domain = load_domain(args.world or "paper", Path.cwd())
    overrides = _overrides(args.state)
    domain.initial_state(overrides)
    positives = [load_demo(path) for path in args.demo]
    negatives = [load_demo(path) for path in args.negative or []]
    user = _user(args.user, domain, overrides)
    session = Session(domain, args.sentence, positives, user, negatives, overrides,
                      untimed=True if args.untimed else None)
    try:
        result = session.run()
    except (SessionError, AnswerError) as error:  # the story first, the questions and answers that led there, then the error
        if args.json:
            print(json.dumps({"formula": None, "error": str(error),
                              "questions": [e.to_json() for e in session.exchanges]}, indent=2))
        elif args.user != "terminal":  # (at the terminal the user saw them)
            _print_exchanges(session.exchanges)
        raise
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
        return 0
    if args.user != "terminal":
        _print_exchanges(result.exchanges)
    print(f"formula       {result.formula}")
    print(f"english       {result.english}")
    if result.ruled_out:
        print("ruled out")
        for candidate, why in result.ruled_out:
            print(f"  {candidate}  by {why}")
    for note in result.notes:
        print(f"note          {note}")
    print(f"interactions  {result.interactions}, candidates enumerated {result.enumerated}, {result.seconds * 1e3:.0f} ms")
    return 0


def _print_exchanges(exchanges) -> None:
    for exchange in exchanges:
        answer = exchange.answer
        shown = ("yes" if answer else "no") if isinstance(answer, bool) else answer
        print(f"Q: {exchange.question.text}\nA: {shown}")
    sys.stdout.flush()  # (before the error line on stderr)


def _bench_command(args: argparse.Namespace) -> int:
    from dialoguestl.dialogue.benchmark import markdown_table, run_benchmark, run_benchmarks, text_table
    from dialoguestl.threads import parallel_jobs

    files = args.benchmark
    json_outs = _report_files(args.json, "bench --json", ".json", files)
    markdown_outs = _report_files(args.markdown, "bench --markdown", ".md", files)
    benchmarks = [load_benchmark(file) for file in files]  # every file read before any sentence is run
    jobs = args.jobs or (None if args.ray else parallel_jobs())
    if jobs == 1 and not args.ray:
        reports = [run_benchmark(benchmark) for benchmark in benchmarks]
    else:
        with _progress("sentences") as progress:
            reports = run_benchmarks(benchmarks, jobs, progress, cluster=args.ray)
    for i, (file, report) in enumerate(zip(files, reports)):
        if len(files) > 1:
            print(("\n" if i else "") + f"== {file}")
        print(text_table(report))
        if json_outs:
            with _writing(json_outs[i], "bench --json"):
                json_outs[i].write_text(json.dumps(report, indent=2) + "\n")
        if markdown_outs:
            with _writing(markdown_outs[i], "bench --markdown"):
                markdown_outs[i].write_text(markdown_table(report))
    return 0


def _report_files(option_value: str | None, option: str, suffix: str, files: list[str]) -> list[Path]:
    """Where each benchmark's report goes: with one file, the file named; with several, a
    folder, each report named after its benchmark file."""
    if option_value is None:
        return []
    if len(files) == 1:
        return [_output(option_value, option, (suffix,))]
    folder = Path(option_value)
    if not folder.is_dir():
        raise UsageError(f"{option} {_short(option_value)!r}: with several benchmark files, give a folder that exists "
                         f"(each report is named after its file)")
    stems = [Path(file).stem for file in files]
    twice = next((stem for stem in stems if stems.count(stem) > 1), None)
    if twice is not None:
        raise UsageError(f"{option}: two benchmark files are named {twice!r}; their reports would overwrite each other")
    return [_output(str(folder / f"{stem}{suffix}"), option, (suffix,)) for stem in stems]


PROGRESS_DELAY = 3  # seconds: work done sooner shows no bar
PROGRESS_INTERVAL = 0.1  # seconds at least between two redraws of a bar


def _bar(unit: str):
    from tqdm import tqdm

    return tqdm(unit=f" {unit}", leave=False, delay=PROGRESS_DELAY, mininterval=PROGRESS_INTERVAL)


@contextmanager
def _progress(unit: str):
    """A progress bar on stderr while work runs longer than ``PROGRESS_DELAY``, when stderr is
    a terminal: ``update(done, total)``, or None."""
    if not sys.stderr.isatty():
        yield None
        return
    with _bar(unit) as bar:
        def update(done: int, total: int) -> None:
            bar.total = total
            bar.update(done - bar.n)

        yield update


@contextmanager
def _searching(quiet: bool = False):
    """The planner's search on stderr as it goes (states explored, the shortest plan it can
    still find), as :func:`_progress` shows work: ``report(explored, bound)``, or None; the
    line is cleared when the search ends (``report.done()``) or the block does."""
    if quiet or not sys.stderr.isatty():
        yield None
        return
    with _bar("states") as bar:
        def report(explored: int, bound: int) -> None:
            bar.set_postfix_str(f"plans of at least {bound} actions", refresh=False)
            bar.update(explored - bar.n)

        report.done = bar.close
        yield report


def _policy_command(args: argparse.Namespace) -> int:
    from dialoguestl.rl.figures import learning_curve
    from dialoguestl.rl.train import NoBehaviour, learn_policy

    formula = _concrete(args.formula, "policy")
    output = _output(args.output, "policy -o", (".zip",))
    stem = output.with_suffix("")
    curve_png = _output(f"{stem}_curve.png", "policy -o (its learning curve)", (".png",))
    path_png = _output(f"{stem}_path.png", "policy -o (its picture)", (".png",))
    domain = load_domain(args.world or "paper", Path.cwd())
    overrides = _overrides(args.state)
    domain.signals([domain.initial_state(overrides)], formula)  # every atom must be the domain's
    at_terminal = not args.json and sys.stderr.isatty()
    try:
        with _searching(args.json) as searching:
            searched = None if searching is None else (lambda _optimum: searching.done())  # (then DQN's own bar)
            learned = learn_policy(domain, formula, overrides, steps=args.steps, seed=args.seed, reward=args.reward,
                                   plan_seconds=args.plan_seconds, early=not args.no_early_stop,
                                   plan_progress=searching, planned=searched, progress_bar=at_terminal)
    except NoBehaviour as error:
        raise UsageError(f"policy: {error}") from None
    optimum, training, greedy = learned.optimum, learned.training, learned.greedy
    with _writing(output, "policy -o"):
        training.model.save(output)
        learning_curve(training.curve.points, curve_png, f"DQN on {formula}")
        domain.picture(greedy.trace).save(path_png)
    report = {
        "formula": str(formula),
        "satisfied": greedy.success_rate == 1.0,
        "robustness": greedy.mean_robustness,
        "episode_length": len(greedy.actions),
        "done_after": greedy.done_at,
        "actions": greedy.actions,
        "optimum_length": None if optimum.actions is None else len(optimum.actions),
        "planner": "complete" if optimum.complete else f"stopped at its {optimum.stopped}",
        "episodes": training.curve.done_episodes,
        "steps": training.steps,
        "stopped_early": training.steps < args.steps,
        "first_perfect_episode": training.curve.first_perfect,
        "seconds": training.seconds,
        "model": str(output), "learning_curve": str(curve_png), "path_picture": str(path_png),
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    shortest = report["optimum_length"] if optimum.actions is not None else f"unknown ({report['planner']})"
    print(f"formula         {formula}")
    print(f"greedy policy   {'satisfies' if report['satisfied'] else 'violates'} it (robustness {report['robustness']:g}), "
          f"done after {report['done_after']} steps (the episode: {report['episode_length']}); the planner's optimum: "
          f"{shortest}")
    print(f"actions         {' '.join(greedy.actions)}")
    stop = f", stopped early at step {training.steps:,} of {args.steps:,}" if report["stopped_early"] else ""
    print(f"training        {report['episodes']} episodes, {training.seconds:.0f} s{stop}; first 100% greedy success "
          f"after {report['first_perfect_episode']} episodes")
    print(f"wrote           {output}, {curve_png}, {path_png}")
    return 0


def _sweep_command(args: argparse.Namespace) -> int:
    from dialoguestl.rl.sweep import markdown, read_spec, sweep
    from dialoguestl.threads import parallel_jobs

    results = _output(args.output, "sweep -o", (".json",))
    _output(str(results.with_suffix(".md")), "sweep -o (its table)", (".md",))
    runs = read_spec(args.spec)
    with _progress("runs") as progress:
        rows = sweep(runs, results, args.jobs or (None if args.ray else parallel_jobs()), progress, cluster=args.ray)
    print(markdown(rows), end="")
    failed = sum(bool(r.get("error")) for r in rows)
    print(f"{len(rows)} runs, {sum(bool(r.get('satisfied')) for r in rows)} satisfied, "
          f"{sum(bool(r.get('optimal')) for r in rows)} as short as the planner's optimum"
          + (f", {failed} failed" if failed else "") + f"; wrote {results} and {results.with_suffix('.md')}")
    return 0


def _plan_command(args: argparse.Namespace) -> int:
    from dialoguestl.rl.planner import plan

    formula = _concrete(args.formula, "plan")
    domain = load_domain(args.world or "paper", Path.cwd())
    overrides = _overrides(args.state)
    domain.signals([domain.initial_state(overrides)], formula)
    with _searching(args.json) as searching:
        result = plan(domain, formula, overrides, seconds=args.seconds, progress_report=searching)
    why = None
    if result.actions is None:
        proof = "no plan exists" if result.complete else f"no plan found (the search stopped at its {result.stopped})"
        why = f"{proof} within the horizon of {result.horizon} steps ({result.explored:,} states explored)"
    if args.json:
        print(json.dumps({"formula": str(formula), "actions": result.actions, "explored": result.explored,
                          "horizon": result.horizon, "complete": result.complete, "stopped": result.stopped,
                          "why": why}, indent=2))
    if why is not None:
        print(f"dialoguestl: {why}", file=sys.stderr)
        return 1
    if args.json:
        return 0
    print(f"{len(result.actions)} actions: {' '.join(result.actions) or '(none: the start already satisfies it)'}")
    print(f"({result.explored:,} states explored, horizon {result.horizon})")
    return 0


def _serve_command(args: argparse.Namespace) -> int:
    import socket

    import uvicorn

    from dialoguestl.web import create_app
    from dialoguestl.web.app import LOCAL_HOSTS, default_db

    db = Path(args.db) if args.db else default_db()
    domain = load_domain(args.world or "paper", Path.cwd())
    try:  # before the models load: a port in use is said at once, not after them
        with socket.create_server((args.host, args.port)):
            pass
    except OSError as error:
        reason = "is in use (another server?)" if error.errno == errno.EADDRINUSE else f"cannot be used: {error.strerror}"
        raise UsageError(f"serve: port {args.port} on {args.host} {reason}; give another with --port") from None
    # as a Host header names them: an IPv6 address in brackets
    hosts = {f"[{name}]" if ":" in name else name for name in (args.host, *(args.allow_host or []))} | set(LOCAL_HOSTS)
    if args.host in ("0.0.0.0", "::"):  # every address of this machine: its own names too
        hosts |= {socket.gethostname(), socket.getfqdn()}
    app = create_app(db, domain, hosts=sorted(hosts))
    print(f"DialogueSTL: loading the language models (sessions in {db}) ...", file=sys.stderr, flush=True)

    class Announcing(uvicorn.Server):
        """Says where the page is once the models are loaded and the port answers."""

        async def startup(self, sockets=None) -> None:
            await super().startup(sockets)
            if self.started:
                print(f"DialogueSTL on http://{args.host}:{args.port}/", file=sys.stderr, flush=True)

    Announcing(uvicorn.Config(app, host=args.host, port=args.port, log_level="warning")).run()
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="dialoguestl", description=__doc__)
    parser.add_argument("--version", action="version", version=f"dialoguestl {__version__}")
    parser.add_argument("--threads", type=_count(1, 4 * (os.cpu_count() or 1)),
                        help=f"CPU threads for PyTorch (the embedder, DQN); default: ${threads.VARIABLE}, else "
                             f"$OMP_NUM_THREADS, else {threads.DEFAULT}")
    commands = parser.add_subparsers(dest="command", required=True)
    formula = commands.add_parser("formula", help="parse a formula; print it, its canonical form, English, robustness")
    formula.add_argument("formula", help='STL text, e.g. "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"')
    formula.add_argument("--signals", type=_text, help="JSON file: {'signals': {atom: [samples]}, 'phrases': {atom: English}}")
    formula.add_argument("--demo", type=_text, help="demo file: the signals come from replaying it in the world")
    formula.add_argument("--world", type=_text, help="built-in domain name or world file (default with --demo: paper)")
    formula.add_argument("--state", action="append", metavar="SETTING=VALUE", help="initial-state override, e.g. lamp=off")
    formula.add_argument("--json", action="store_true", help="print the report as JSON")
    formula.set_defaults(run=_formula_command)

    parse = commands.add_parser("parse", help="what the language layer reads in a sentence")
    parse.add_argument("sentence", help='e.g. "Turn on the lamp before picking up the purple cube"')
    parse.add_argument("--world", type=_text, help="built-in domain name or world file (default: paper)")
    parse.add_argument("--json", action="store_true", help="print the result as JSON")
    parse.add_argument("--trace", action="store_true",
                       help="also show each pass of the language layer that changed the reading, and what it changed")
    parse.set_defaults(run=_parse_command)

    learn = commands.add_parser("learn", help="the dialogue: a sentence and demonstrations in, an STL formula out")
    learn.add_argument("sentence", help='e.g. "Turn on the lamp, then pick up the purple cube"')
    learn.add_argument("--demo", type=_text, action="append", required=True, help="demo file of a positive demonstration")
    learn.add_argument("--negative", type=_text, action="append", help="demo file of a negative demonstration")
    learn.add_argument("--world", type=_text, help="built-in domain name or world file (default: paper)")
    learn.add_argument("--state", action="append", metavar="SETTING=VALUE", help="initial-state override, e.g. lamp=off")
    learn.add_argument("--untimed", action="store_true", help="no time limits: every bound is [0,inf] (untimed worlds say so themselves)")
    learn.add_argument("--user", type=_text, default="terminal", help="terminal (default), scripted:FILE or oracle:FORMULA")
    learn.add_argument("--json", action="store_true", help="print the result as JSON")
    learn.set_defaults(run=_learn_command)

    bench = commands.add_parser("bench", help="every sentence of benchmark files with the oracle user")
    bench.add_argument("benchmark", nargs="+", type=_text, help="benchmark JSON file(s)")
    bench.add_argument("--jobs", type=_count(1, 256), help="worker processes, each loading the models once (default: "
                       "the cores the thread policy allows; 1 runs in this process; with --ray, tasks at once, "
                       "default as many as the cluster has cores)")
    bench.add_argument("--ray", type=_text, metavar="ADDRESS", help=RAY_HELP)
    bench.add_argument("--json", type=_text, help="write the full report here (with several files: into this folder)")
    bench.add_argument("--markdown", type=_text, help="write the summary table here (with several files: into this folder)")
    bench.set_defaults(run=_bench_command)

    policy = commands.add_parser("policy", help="learn a policy for a formula with deep Q-learning")
    policy.add_argument("formula")
    policy.add_argument("--world", type=_text, help="built-in domain name or world file (default: paper)")
    policy.add_argument("--state", action="append", metavar="SETTING=VALUE", help="initial-state override")
    policy.add_argument("--steps", type=_count(1, 10_000_000), default=30_000, help="training steps (default 30000)")
    policy.add_argument("--seed", type=_count(0, 2**32 - 1), default=0)
    policy.add_argument("--reward", choices=rl.REWARD_NAMES,
                        help="default: steps for an untimed task, shaped for a timed one")
    policy.add_argument("--no-early-stop", action="store_true",
                        help="train all --steps (by default training stops once the greedy policy is as short as "
                             "the planner's optimum, or, if the planner gives up, has satisfied the formula in "
                             "several evaluations in a row)")
    policy.add_argument("--plan-seconds", type=_count(1, 86_400), default=60,
                        help="time for the planner's optimum (default 60); past it, training goes on without it")
    policy.add_argument("-o", "--output", type=_text, required=True, help="model file (.zip); pictures are written beside it")
    policy.add_argument("--json", action="store_true", help="print the figures as JSON")
    policy.set_defaults(run=_policy_command)

    sweep = commands.add_parser("sweep", help="train many policies: a spec's targets x worlds x seeds, on all cores")
    sweep.add_argument("spec", type=_text, help="sweep spec (JSON; see dialoguestl.rl.sweep)")
    sweep.add_argument("-o", "--output", type=_text, required=True,
                       help="results (.json, and its table beside it as .md); runs already in it are not run again")
    sweep.add_argument("--jobs", type=_count(1, 256), help="worker processes (default: the cores the thread policy "
                       "allows; with --ray, runs at once, default as many as the cluster has cores)")
    sweep.add_argument("--ray", type=_text, metavar="ADDRESS", help=RAY_HELP)
    sweep.set_defaults(run=_sweep_command)

    plan = commands.add_parser("plan", help="the shortest action sequence that satisfies a formula")
    plan.add_argument("formula")
    plan.add_argument("--world", type=_text, help="built-in domain name or world file (default: paper)")
    plan.add_argument("--state", action="append", metavar="SETTING=VALUE", help="initial-state override")
    plan.add_argument("--seconds", type=_count(1, 86_400), default=600,
                      help="give up after this many seconds (default 600)")
    plan.add_argument("--json", action="store_true")
    plan.set_defaults(run=_plan_command)

    check = commands.add_parser("check", help="replay every demonstration of a benchmark file against its targets")
    check.add_argument("benchmark", help="benchmark JSON file")
    check.set_defaults(run=_check_command)

    world = commands.add_parser("world", help="what a world holds; --json prints a built-in world's file to copy and edit")
    world.add_argument("world", help="built-in domain name or world file")
    world.add_argument("--json", action="store_true", help="print the world file (e.g. > mine.json, then edit it)")
    world.set_defaults(run=_world_command)

    render = commands.add_parser("render", help="draw the world, and a demonstration's path over it")
    render.add_argument("--world", type=_text, help="built-in domain name or world file (default: paper)")
    render.add_argument("--state", action="append", metavar="SETTING=VALUE", help="initial-state override, e.g. fire=on")
    render.add_argument("--demo", type=_text, help="demo file: a JSON list of action tokens")
    render.add_argument("-o", "--output", type=_text, help="PNG file to write")
    render.add_argument("--ascii", action="store_true", help="print the picture as text")
    render.set_defaults(run=_render_command)

    serve = commands.add_parser("serve", help="the web page: type, demonstrate, answer, watch the robot learn")
    serve.add_argument("--host", type=_text, default="127.0.0.1", help="address to bind (default 127.0.0.1: this machine only)")
    serve.add_argument("--port", type=_count(1, 65535), default=8000)
    serve.add_argument("--db", type=_text, help="SQLite file for the sessions (default ~/.local/share/dialoguestl/sessions.sqlite3)")
    serve.add_argument("--world", type=_text, help="built-in domain name or world file (default: paper)")
    serve.add_argument("--allow-host", type=_text, action="append", metavar="NAME",
                       help="a host name the page may be reached by besides this machine's own (e.g. behind a proxy); "
                            "requests for any other name are refused")
    serve.set_defaults(run=_serve_command)
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as done:  # --help, --version, or a usage error already printed in one line
        return int(done.code or 0)
    if args.threads is not None:
        os.environ[threads.VARIABLE] = str(args.threads)
    try:
        code = args.run(args)
        sys.stdout.flush()  # (here, so a reader that stopped early is met below)
        return code
    except KeyboardInterrupt:
        print("\ndialoguestl: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader stopped early ("dialoguestl world drone | head"): nothing is wrong
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # (so the exit's flush does not fail again)
        return 0
    except stl.ParseError as error:
        caret = "\n".join("  " + line for line in error.caret().splitlines())
        print(f"dialoguestl: formula: {_cut(str(error))}\n{caret}", file=sys.stderr)
    except Exception as error:
        if not isinstance(error, (UsageError, *_user_errors())):
            raise
        print(f"dialoguestl: {_cut(str(error))}", file=sys.stderr)
    return 2


def _cut(message: str, word: int = 100, line: int = 1_000) -> str:
    """An error line of sensible length whatever it quotes (a key of 500,000 characters):
    each overlong word, then the line, cut in the middle."""
    message = " ".join(_short(part, word) for part in message.split(" "))
    return _short(message, line)


def _user_errors() -> tuple[type[Exception], ...]:
    found = []
    for module, names in USER_ERRORS.items():
        if module in sys.modules:
            found += [getattr(sys.modules[module], name) for name in ([names] if isinstance(names, str) else names)]
    return tuple(found)


if __name__ == "__main__":
    sys.exit(main())
