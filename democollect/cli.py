"""The `democollect` command. The only place that prints or parses argv.

Each command imports what it needs when it runs, so `democollect --help` is instant and
an optional extra (lerobot) is only needed by the command that uses it.
"""

from __future__ import annotations

import functools
import json
import os
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

import click

from democollect import __version__
from democollect.errors import DemocollectError, user_message
from democollect.link.endpoint import STATION_PORT

if TYPE_CHECKING:
    from democollect.recipes import Recipe


class _Cli(click.Group):
    """The command group: every command runs under its error handler.

    An error meant for the user (see errors.user_message) is printed as `error: MESSAGE`
    on stderr with exit status 1; click's usage errors keep their status 2; anything
    else is a bug and keeps its traceback. Ctrl-C ends any command with status 130, as a
    shell expects, and no traceback.
    """

    def invoke(self, ctx: click.Context) -> Any:
        try:
            return super().invoke(ctx)
        except KeyboardInterrupt:
            click.echo("interrupted", err=True)
            ctx.exit(130)
        except (DemocollectError, OSError) as err:
            message = user_message(err)
            if message is None:
                raise
            click.echo(f"error: {message}", err=True)
            ctx.exit(1)


def _echo_json(data: object) -> None:
    click.echo(json.dumps(data, indent=2, default=str))


def _recipe_dirs_option(f: Callable[..., Any]) -> Callable[..., Any]:
    return click.option("--recipes", "recipe_dirs", multiple=True,
                        type=click.Path(exists=True, file_okay=False, path_type=Path),
                        help="a folder of recipes, searched before the others (repeatable)")(f)


def _recipe_options(f: Callable[..., Any]) -> Callable[..., Any]:
    """--task (alias --recipe) and --recipes; the command gets the loaded `recipe` instead."""

    @functools.wraps(f)
    def wrapper(*args: Any, task: str, recipe_dirs: tuple[Path, ...], **kwargs: Any) -> Any:
        from democollect.recipes import load_recipe

        return f(*args, recipe=load_recipe(task, extra_dirs=recipe_dirs), **kwargs)

    return click.option("--task", "--recipe", "task", default="stack_blocks", show_default=True,
                        help="task name, or path to a recipe YAML file")(_recipe_dirs_option(wrapper))


@contextmanager
def _working(label: str, seconds: float | None = None, enabled: bool = True) -> Iterator[None]:
    """A progress bar on stderr (a terminal only) while a long command works: by elapsed time
    when the command runs for a known time, else a spinner with the time elapsed."""
    if not enabled or not sys.stderr.isatty():
        yield
        return
    from rich.console import Console
    from rich.progress import BarColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    bar = Progress(SpinnerColumn(), TextColumn("{task.description}"), BarColumn(), TimeElapsedColumn(),
                   console=Console(stderr=True), transient=True)
    done = threading.Event()
    with bar:
        task = bar.add_task(label, total=seconds)
        if seconds:
            start = time.monotonic()

            def tick() -> None:
                while not done.wait(0.2):
                    bar.update(task, completed=min(time.monotonic() - start, seconds))

            threading.Thread(target=tick, name="progress", daemon=True).start()
        try:
            yield
        finally:
            done.set()


@contextmanager
def _frames_bar(label: str, enabled: bool = True) -> Iterator[Callable[[int, int | None], None] | None]:
    """A progress bar on stderr (a terminal only) fed with (done, total) by the work itself."""
    if not enabled or not sys.stderr.isatty():
        yield None
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    bar = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                   console=Console(stderr=True), transient=True)
    with bar:
        task = bar.add_task(label, total=None)
        yield lambda done, total: bar.update(task, completed=done, total=total)


def _table(title: str, rows: list[tuple[str, object]]) -> None:
    click.echo(title)
    width = max(len(k) for k, _ in rows)
    for k, v in rows:
        if isinstance(v, float):
            v = f"{v:.4g}"
        click.echo(f"  {k:<{width}}  {v}")


@click.group(cls=_Cli, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="democollect")
def main() -> None:
    """Record robot demonstrations collected by VR teleoperation.

    A headset streams goal poses over UDP; democollect drives the robot (a pybullet Panda
    in sim, or hardware) inside safety walls, streams the scene back, records every
    episode to MCAP, exports LeRobot datasets and replays episodes into the sim.
    """


# --- sim -----------------------------------------------------------------------------------


_OBJECTS_HELP = ("where the objects come from: truth (the simulator's poses) or vision (the AprilTag tracker on the "
                 "recipe's cameras); auto: vision when a recipe camera can read the tags, else truth")


def _objects_option(f):
    return click.option("--objects", type=click.Choice(["auto", "truth", "vision"]), default="auto", show_default=True,
                        help=_OBJECTS_HELP)(f)


@main.command("sim")
@_recipe_options
@_objects_option
@click.option("--operator", default="scripted", show_default=True)
@click.option("--episodes", default=20, show_default=True, type=click.IntRange(min=1))
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--rate", "rate_hz", default=None, type=float, help="operator rate (Hz); default the recipe's headset rate")
@click.option("--out", "out_dir", default=None, type=click.Path(file_okay=False, path_type=Path),
              help="also record each episode to OUT/<task>/ (sim-time MCAP files, as `record` writes)")
@click.option("--protocol", type=click.Choice(["v1", "openvr"]), default="v1", show_default=True,
              help="what the simulated headset speaks (openvr: the reference app's text protocol)")
@click.option("--json", "as_json", is_flag=True, help="print one JSON object")
def sim_cmd(recipe: Recipe, objects: str, operator: str, episodes: int, seed: int, rate_hz: float | None,
            out_dir: Path | None, protocol: str, as_json: bool) -> None:
    """Run a simulated operator on the sim: the station core on the sim clock, as fast as possible."""
    from democollect.session import run_sim

    result = run_sim(recipe, operator, episodes, seed, rate_hz=rate_hz, out_dir=out_dir, protocol=protocol,
                     objects=objects)
    if as_json:
        _echo_json(result)
        return
    for ep in result.get("results", []):
        click.echo(f"episode {ep['episode']:3d}  seed {ep['seed']:4d}  {'success' if ep['success'] else 'failure'}  {ep.get('duration_s', 0):.1f} s")
    click.echo(f"{result['successes']}/{result['episodes']} succeeded (success rate {result['success_rate']:.2f})")


@main.command("eval")
@_recipe_options
@click.option("--policy", "policy_dir", required=True, type=click.Path(exists=True, file_okay=False, path_type=Path),
              help="a `lerobot-train` output directory, one of its checkpoints, or its pretrained_model folder")
@click.option("--episodes", default=50, show_default=True, type=click.IntRange(min=1))
@click.option("--seed", default=None, type=int,
              help="first layout seed (default: past every seed of the dataset the policy was trained on)")
@click.option("--fps", default=None, type=click.IntRange(min=1), help="frames a second (default the recipe's record_fps)")
@click.option("--images", is_flag=True, help="render the recipe's cameras for a policy that reads images")
@click.option("--video", "video_dir", default=None, type=click.Path(file_okay=False, path_type=Path),
              help="write one MP4 per episode here (the recipe's first camera)")
@click.option("--out", "record_dir", default=None, type=click.Path(file_okay=False, path_type=Path),
              help="also record each episode to OUT/<task>/ (MCAP, as `sim --out`)")
@click.option("--device", default="cpu", show_default=True, help="torch device")
@click.option("--time-limit", "time_limit_s", default=None, type=click.FloatRange(min=0, min_open=True),
              help="episode time limit (s); default the recipe's")
@click.option("--json", "as_json", is_flag=True, help="print one JSON object")
def eval_cmd(recipe: Recipe, policy_dir: Path, episodes: int, seed: int | None, fps: int | None, images: bool,
             video_dir: Path | None, record_dir: Path | None, device: str, time_limit_s: float | None,
             as_json: bool) -> None:
    """Run a trained LeRobot policy in the sim with the export's features; report its success rate."""
    from democollect.learning.run_eval import run_eval

    def say(line: str) -> None:
        if not as_json:
            click.echo(line)

    result = run_eval(recipe, policy_dir, episodes, seed=seed, fps=fps, images=images, video_dir=video_dir,
                      record_dir=record_dir, device=device, time_limit_s=time_limit_s, on_event=say)
    if as_json:
        _echo_json(result)
        return
    click.echo(f"{result['successes']}/{result['episodes']} succeeded (success rate {result['success_rate']:.2f}), "
               f"mean {result['mean_steps']:.0f} steps, {result['wall_hits']} wall hits")


# --- teleop / headset / record -------------------------------------------------------------


def _station_options(f):
    f = click.option("--host", default="0.0.0.0", show_default=True, help="address the station listens on")(f)
    f = click.option("--port", default=STATION_PORT, show_default=True, type=int, help="UDP port the station listens on")(f)
    f = click.option("--seed", default=0, show_default=True, type=int)(f)
    f = click.option("--operator", default=None, help="simulated headset's operator (default scripted)")(f)
    f = click.option("--headset", type=click.Choice(["udp", "sim", "web"]), default="udp", show_default=True,
                     help="udp: wait for a real headset; sim: a simulated headset in-process; web: serve the "
                          "browser headset page (WebXR, or a desktop gizmo) over HTTPS (docs/webxr.md)")(f)
    f = click.option("--web-port", default=8443, show_default=True, type=click.IntRange(0, 65535),
                     help="with --headset web: the TCP port of its HTTPS page and secure WebSocket")(f)
    f = click.option("--protocol", type=click.Choice(["auto", "v1", "openvr"]), default="auto", show_default=True,
                     help="what the headset speaks: auto (told by its first datagram), v1, or openvr (the reference "
                          "Unity app's text protocol); with --headset sim, openvr makes the simulated headset speak it")(f)
    f = _objects_option(f)
    f = click.option("--realtime", is_flag=True,
                     help="run the loop thread at real-time priority (SCHED_FIFO; needs root or CAP_SYS_NICE)")(f)
    f = click.option("--insecure", is_flag=True,
                     help="no pairing: any machine that reaches the port can drive the robot (closed networks "
                          "only, docs/security.md)")(f)
    return _recipe_options(f)


def _say_insecure(insecure: bool) -> None:
    if insecure:
        click.secho("WARNING: --insecure: pairing is off. Any machine that can send to this station's UDP port can "
                    "drive the robot. Use it only on a closed network (docs/security.md).", fg="red", bold=True, err=True)


def _show_pairing(pairing, address: tuple[str, int], host: str) -> list[str]:  # noqa: ANN001 - a link Pairing
    """Print how to pair (code, QR code) on stderr; the lines for the status panel."""
    from democollect.session.pairing_view import pairing_lines

    lines = pairing_lines(pairing, host, address[1])
    for line in lines:
        click.echo(line, err=True)
    return [lines[0]]


def _listening(host: str) -> Callable[[tuple[str, int]], None]:
    """What to print once the station waits for a real headset: every address to point it at."""

    def say(address: tuple[str, int]) -> None:
        from democollect.link.addresses import listening_addresses

        port = address[1]
        where = ", ".join(listening_addresses(host)) or host
        click.echo(f"station listening on UDP port {port} ({host}); point the headset app at one of: {where} "
                   f"(port {port}); the protocol it speaks is shown once it is heard", err=True)

    return say


def _web_access(say: Callable[[str], None]) -> Callable[[object], None]:
    """What to print once the web headset's page is served: its URL (and a QR code of it),
    the pairing code, the certificate's fingerprint."""

    def tell(access) -> None:  # noqa: ANN001 - a web.station.WebHeadsetAccess
        for line in access.lines():
            say(line)
        qr = access.qr_text()
        if qr is not None:
            click.echo(qr, err=True)
        else:
            say("  (no QR code: pip install segno to show one)")

    return tell


@main.command("teleop")
@_station_options
@click.option("--duration", default=None, type=float, help="seconds to run (default: until Ctrl-C or the episodes are done)")
@click.option("--episodes", default=None, type=click.IntRange(min=1), help="with --headset sim: run this many operator episodes")
@click.option("--json", "as_json", is_flag=True)
def teleop_cmd(recipe, insecure, realtime, objects, headset, web_port, protocol, operator, seed, port, host, duration, episodes,
               as_json) -> None:
    """Run the teleop loop without recording."""
    from democollect.session import run_teleop

    _say_insecure(insecure)
    result = run_teleop(recipe, headset=headset, operator=operator or "scripted", seed=seed, host=host, port=port,
                        duration_s=duration, episodes=episodes, on_event=None if as_json else click.echo,
                        on_listening=_listening(host), protocol=protocol, objects=objects, realtime=realtime,
                        insecure=insecure, on_pairing=lambda p, a: _show_pairing(p, a, host),
                        web_port=web_port, on_web=_web_access(lambda line: click.echo(line, err=True)))
    if as_json:
        _echo_json(result)
    else:
        _table("teleop", [(k, v) for k, v in result.items() if not isinstance(v, (list, dict))])
    if result["interrupted"]:
        click.echo("interrupted (Ctrl-C)", err=True)
        click.get_current_context().exit(130)


@main.command("record")
@_station_options
@click.option("--episodes", default=None, type=click.IntRange(min=1), help="episodes to keep (default: until quit)")
@click.option("--out", "out_dir", default="recordings", show_default=True,
              type=click.Path(file_okay=False, path_type=Path), help="recordings folder (made if missing)")
@click.option("--time-limit", default=None, type=float, help="episode time limit (s); default the recipe's")
@click.option("--reset-time", default=None, type=float, help="pause between episodes (s); default the recipe's")
@click.option("--dataset", "dataset_dir", default=None, type=click.Path(file_okay=False, path_type=Path),
              help="also append each kept episode to the LeRobot dataset DIR as it is labelled (created, or resumed)")
@click.option("--repo-id", default=None, help="with --dataset: its repo id (default democollect/<name of DIR>)")
@click.option("--live", "live_port", default=None, type=click.IntRange(0, 65535),
              help="serve the recorded streams live to Foxglove on this WebSocket port (0: any free port)")
@click.option("--live-host", default="127.0.0.1", show_default=True, help="with --live: the address to serve on")
@click.option("--json", "as_json", is_flag=True, help="print a JSON summary at the end (no live view)")
def record_cmd(recipe, insecure, realtime, objects, headset, web_port, protocol, operator, seed, port, host, episodes, out_dir,
               time_limit, reset_time, dataset_dir, repo_id, live_port, live_host, as_json) -> None:
    """Record episodes to MCAP: one file per episode in OUT/<task>/."""
    from democollect.session import run_record
    from democollect.session.status_view import StatusView

    _say_insecure(insecure)
    view = StatusView(enabled=not as_json, interactive=True)  # keys in every mode, the sim headset's too
    say = _listening(host)
    appender = None
    if dataset_dir is not None:
        from democollect.export.append_process import DatasetAppender

        appender = DatasetAppender(dataset_dir, repo_id)
    live = None
    if live_port is not None:
        from democollect.episodes.live_view import LiveView

        live = LiveView(live_host, live_port)
        click.echo(f"live view: open ws://{live_host}:{live.port} in Foxglove (Open connection > Foxglove WebSocket)", err=True)

    def on_listening(address: tuple[str, int]) -> None:
        say(address)
        from democollect.link.addresses import listening_addresses

        where = ", ".join(f"{a}:{address[1]}" for a in listening_addresses(host)) or f"{host}:{address[1]}"
        view.listening([f"UDP {where}"])  # the panel's one place for the addresses

    def on_pairing(pairing, address: tuple[str, int]) -> None:  # noqa: ANN001 - a link Pairing
        view.listening(view.listening_lines + _show_pairing(pairing, address, host))

    tell_web = _web_access(lambda line: click.echo(line, err=True))

    def on_web(access) -> None:  # noqa: ANN001 - a web.station.WebHeadsetAccess
        tell_web(access)
        view.listening([f"web {access.urls[0]}"])

    def on_manager(manager) -> None:  # noqa: ANN001 - an EpisodeManager
        view.attach(manager)
        if appender is not None:
            manager.on_episode = lambda e: appender.submit(e.path) if e.label.kept and e.path else None

    def on_status(status: dict) -> None:
        view.update(status)
        for r in appender.poll() if appender is not None else ():
            view.event(r.line())

    try:
        with view:
            summary = run_record(
                recipe, headset=headset, operator=operator or ("scripted" if headset == "sim" else "human"), seed=seed,
                host=host, port=port, episodes=episodes, out_dir=out_dir, time_limit_s=time_limit,
                reset_time_s=reset_time, on_event=view.event, on_status=on_status, on_manager=on_manager,
                on_listening=on_listening, protocol=protocol, objects=objects, live=live, realtime=realtime,
                insecure=insecure, on_pairing=on_pairing,
                web_port=web_port, on_web=on_web,
            )
    finally:
        if live is not None:
            live.close()
    appended = []
    if appender is not None:
        if appender.submitted > len(appender.done) and not as_json:
            click.echo(f"appending to {appender.root} ...", err=True)
        for r in appender.close():
            if not as_json:
                click.echo(r.line())
        appended = appender.done
    result = {
        "episodes": [
            {"index": e.index, "label": e.label, "path": str(e.path) if e.path else None, "duration_s": round(e.duration_s, 2), "reason": e.reason}
            for e in summary.episodes
        ],
        "kept": len(summary.kept),
        "error": summary.error,
        "interrupted": summary.interrupted,
    }
    if appender is not None:
        result["dataset"] = {"root": str(appender.root), "repo_id": appender.repo_id,
                             "appended": [vars(r) for r in appended]}
    if as_json:
        _echo_json(result)
    else:
        for e in result["episodes"]:
            click.echo(f"episode {e['index']}: {e['label']:<9} {e['duration_s']:6.1f} s  {e['path'] or ''}")
        if not result["episodes"]:
            click.echo("no episodes recorded")
        empty = sum(1 for e in summary.episodes if e.label == "empty")
        if empty:
            click.echo(f"{empty} episode(s) labelled empty: no headset goal reached the robot (not counted, not exported)")
        if appender is not None:
            n = sum(1 for r in appended if r.index is not None)
            click.echo(f"dataset {appender.repo_id} at {appender.root}: {n} episode(s) appended this session")
            click.echo(f"load it with:\n  {_load_snippet(appender.repo_id, appender.root)}")
    if summary.error:
        raise DemocollectError(summary.error)
    if summary.interrupted:
        click.echo("interrupted (Ctrl-C): every episode recorded so far is kept", err=True)
        click.get_current_context().exit(130)


@main.command("headset")
@click.option("--station", "station_addr", required=True, help="HOST:PORT of the station")
@_recipe_options
@click.option("--operator", default="scripted", show_default=True)
@click.option("--rate", "rate_hz", default=None, type=float, help="frame rate (Hz); default the recipe's headset rate")
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--duration", default=None, type=float, help="seconds to run (default: until the station says done)")
@click.option("--protocol", type=click.Choice(["v1", "openvr"]), default="v1", show_default=True,
              help="openvr: speak the reference app's text protocol (no buttons: start and stop at the station)")
@click.option("--pairing-code", envvar="DEMOCOLLECT_PAIRING_CODE", default=None,
              help="the code the station shows at start (v1; or set DEMOCOLLECT_PAIRING_CODE)")
@click.option("--insecure", is_flag=True, help="send without pairing (a station run with --insecure)")
@click.option("--json", "as_json", is_flag=True)
def headset_cmd(station_addr, recipe, operator, rate_hz, seed, duration, protocol, pairing_code, insecure,
                as_json) -> None:
    """A simulated headset: a scripted operator talking to a station over UDP."""
    from democollect.link.pairing import Pairing, PairingError
    from democollect.operators.sim_headset import SimulatedHeadset

    host, _, port = station_addr.rpartition(":")
    if not host or not port.isdigit():
        raise click.BadParameter("expected HOST:PORT", param_hint="--station")
    pairing = None
    if protocol == "v1" and not insecure:
        if pairing_code is None:
            raise click.UsageError("give the station's pairing code (--pairing-code, shown by the station at start), "
                                   "or --insecure for a station run with --insecure")
        try:
            pairing = Pairing(pairing_code)
        except PairingError as err:
            raise click.BadParameter(str(err), param_hint="--pairing-code") from None
    headset = SimulatedHeadset(recipe, (host, int(port)), operator=operator, rate_hz=rate_hz, seed=seed,
                               protocol=protocol, pairing=pairing, ages_every_s=1.0)
    report = headset.run(duration_s=duration)
    if as_json:
        _echo_json(report.to_dict())
    else:
        out = report.to_dict()
        rows = [(k, v) for k, v in out.items() if not isinstance(v, (list, dict))]
        rows += [(f"scene {k}", v) for k, v in (out.get("scene_age") or {}).items()]  # how stale its scene was
        _table("headset", rows)


# --- files ---------------------------------------------------------------------------------


@main.command("inspect")
@click.argument("path", type=click.Path(exists=True, path_type=Path))
@click.option("--json", "as_json", is_flag=True)
def inspect_cmd(path: Path, as_json: bool) -> None:
    """Per episode: task, label, duration and per stream count, rate and largest gap."""
    from democollect.episodes.inspect import inspect_dir, inspect_file

    info = inspect_dir(path) if path.is_dir() else inspect_file(path)
    if path.is_dir() and not info["episodes"]:
        raise DemocollectError(f"no recordings (*.mcap) found in {path}")
    if as_json:
        _echo_json(info)
        return
    if path.is_dir():
        click.echo(f"{'file':<48} {'task':<14} {'label':<9} {'duration':>9} {'messages':>9} complete")
        for row in info["episodes"]:
            click.echo(f"{Path(row['path']).name:<48} {str(row.get('task')):<14} {str(row.get('label')):<9} "
                       f"{row.get('duration_s', 0):8.1f}s {row.get('messages', 0):9d} {row.get('complete')}")
        t = info["totals"]
        labels = ", ".join(f"{n} {k}" for k, n in t.get("labels", {}).items())
        click.echo(f"{t.get('files', 0)} episodes ({labels}), {t.get('unfinished', 0)} unfinished, "
                   f"{t.get('duration_s', 0):.1f} s, {t.get('messages', 0)} messages")
        return
    click.echo(f"{path}\n  task {info['task']}  label {info['label']}  duration {info['duration_s']:.2f} s  complete {info['complete']}")
    if not info["complete"]:
        click.echo(f"  UNFINISHED: {info.get('message', 'run democollect recover on it')}")
    click.echo(f"  {'topic':<28} {'count':>7} {'rate Hz':>9} {'max gap s':>10}")
    for topic, c in sorted(info["channels"].items()):
        click.echo(f"  {topic:<28} {c['count']:7d} {c['rate_hz']:9.2f} {c['max_gap_s']:10.3f}")


@main.command("recover")
@click.argument("path", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option("--out", "out", default=None, type=click.Path(path_type=Path), help="output file (default FILE.recovered.mcap)")
@click.option("--overwrite", is_flag=True)
@click.option("--json", "as_json", is_flag=True)
def recover_cmd(path: Path, out: Path | None, overwrite: bool, as_json: bool) -> None:
    """Write a complete MCAP from an unfinished one (after a crash or kill -9)."""
    from democollect.episodes.inspect import require_democollect
    from democollect.episodes.recover import recover

    if require_democollect(path) is None:
        raise DemocollectError(f"{path} holds no MCAP records (the recorder stopped before writing any): nothing to recover")
    try:
        summary = recover(path, out, overwrite=overwrite)
    except ValueError as err:  # e.g. --out naming the source
        raise DemocollectError(str(err)) from None
    data = summary.to_dict() if hasattr(summary, "to_dict") else vars(summary)
    if as_json:
        _echo_json(data)
    else:
        for line in summary.lines():
            click.echo(line)


@main.command("export")
@click.option("--format", "fmt", type=click.Choice(["lerobot"]), default="lerobot", show_default=True)
@click.option("--in", "inputs", required=True, multiple=True, type=click.Path(exists=True, path_type=Path),
              help="a recordings directory or MCAP files (repeatable)")
@click.option("--out", "out", required=True, type=click.Path(path_type=Path), help="dataset directory")
@click.option("--repo-id", default=None, help="dataset repo id (default democollect/<name of OUT>)")
@click.option("--fps", default=None, type=click.IntRange(min=1),
              help="frame rate, a whole number as LeRobot datasets have (default the recipe's record_fps)")
@click.option("--only", type=click.Choice(["success", "all"]), default="success", show_default=True)
@click.option("--keep-gappy", is_flag=True, help="keep episodes whose streams have gaps beyond the tolerance")
@click.option("--overwrite", is_flag=True)
@click.option("--render/--no-render", default=True, show_default=True,
              help="re-render sim episodes' cameras at every frame from the recorded robot and object states "
                   "(the default for sim episodes with cameras); --no-render keeps the recorded frames. "
                   "Real-camera episodes always keep theirs")
@click.option("--image-size", default=None, metavar="WxH", help="size of the re-rendered cameras, e.g. 224x224 "
              "(default the recipe's)")
@click.option("--camera", "cameras", multiple=True, metavar="NAME[=SPEC]",
              help="an extra re-rendered viewpoint (repeatable): NAME, a recipe camera (e.g. tags), or "
                   "'NAME={position: [x, y, z], look_at: [x, y, z]}' with any recipe camera field (up, fov_deg, "
                   "width, height)")
@click.option("--render-workers", default=None, type=click.IntRange(min=0),
              help="render processes (default one per core; 0 renders in this process)")
@click.option("--images/--no-images", default=True, show_default=True,
              help="--no-images leaves every camera out: a state-only dataset (state, environment_state, "
                   "action) for a policy that reads no images")
@click.option("--trim-idle", is_flag=True,
              help="cut the operator's pauses (frames where neither hand, gripper nor goal moves) to their first "
                   "2 frames, so a policy that reads only the present state is not taught to stay put; the cuts "
                   "are listed in meta/democollect.json")
@click.option("--json", "as_json", is_flag=True)
def export_cmd(fmt, inputs, out, repo_id, fps, only, keep_gappy, overwrite, render, image_size, cameras,
               render_workers, images, trim_idle, as_json) -> None:
    """Export recorded episodes as a LeRobot dataset."""
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    from democollect.export.idle import DEFAULT_KEEP
    from democollect.export.lerobot_export import export_lerobot

    if not images and (image_size or cameras):
        raise click.UsageError("--image-size and --camera are about images: they cannot go with --no-images")
    options = _render_options(render, image_size, cameras, render_workers)
    kw = {"repo_id": repo_id, "fps": fps, "only": only, "overwrite": overwrite, "keep_gappy": keep_gappy,
          "render": options, "images": images, "trim_idle": DEFAULT_KEEP if trim_idle else None}

    bar = None
    if not as_json:
        from rich.progress import Progress

        bar = Progress(transient=True)
    if bar is not None:
        with bar:
            task_id = bar.add_task("exporting", total=None)
            summary = export_lerobot(list(inputs), out, **kw,
                                     progress=lambda p: bar.update(task_id, completed=p.done, total=p.total))
    else:
        summary = export_lerobot(list(inputs), out, **kw)
    data = summary.to_dict()
    if as_json:
        _echo_json(data)
        return
    _table(f"exported to {out}", [
        ("episodes in", data["episodes_in"]), ("episodes out", data["episodes"]), ("skipped", data["skipped"]),
        ("frames", data["frames"]),
        *([("pause frames cut", sum(e["idle_frames_dropped"] for e in data["exported"]))] if trim_idle else []),
        ("size on disk", f"{data['size_bytes'] / 1e6:.1f} MB"), ("time", f"{data['seconds']:.1f} s"),
        ("repo id", data["repo_id"]), ("root", str(Path(out).resolve())),
    ])
    for s in data["skipped_reasons"]:
        click.echo(f"  skipped {s['path']}: {s['reason']}")
    click.echo("load it with:")
    click.echo(f"  {_load_snippet(data['repo_id'], Path(out))}")


def _render_options(render: bool, image_size: str | None, cameras: tuple[str, ...], workers: int | None):  # noqa: ANN202
    """export's re-rendering options (None: --no-render); a usage error for a malformed size or camera."""
    from democollect.export.render import RenderOptions, parse_camera, parse_image_size

    if not render:
        if image_size or cameras:
            raise click.UsageError("--image-size and --camera re-render cameras: they cannot go with --no-render")
        return None
    try:
        size = parse_image_size(image_size) if image_size else None
        extras = tuple(parse_camera(c) for c in cameras)
    except ValueError as e:
        raise click.UsageError(str(e)) from None
    names = [e.name for e in extras]
    if len(set(names)) != len(names):
        raise click.UsageError(f"--camera: each extra viewpoint needs its own name (got {', '.join(names)})")
    return RenderOptions(image_size=size, cameras=extras, workers=workers)


def _load_snippet(repo_id: str, root: Path) -> str:
    """One line of Python that opens the dataset with LeRobot."""
    return (f"from lerobot.datasets.lerobot_dataset import LeRobotDataset; "
            f"ds = LeRobotDataset({repo_id!r}, root={str(root.resolve())!r})")


@main.command("replay")
@click.argument("path", required=False, type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option("--dataset", default=None, type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option("--episode", default=0, show_default=True, type=int, help="episode index in --dataset")
@click.option("--speed", default=1.0, show_default=True, type=float, help="playback speed (0: as fast as possible)")
@click.option("--video", default=None, type=click.Path(path_type=Path), help="render the replay to this MP4")
@click.option("--camera", default=None, help="with --video: a recipe camera by name (default the replay's view of the whole arm)")
@click.option("--overlay", is_flag=True, help="with --video: time, episode and label on each frame")
@click.option("--json", "as_json", is_flag=True)
def replay_cmd(path, dataset, episode, speed, video, camera, overlay, as_json) -> None:
    """Replay a recorded episode (MCAP) or a dataset episode into the sim."""
    from democollect.replay import replay_dataset, replay_mcap

    if (path is None) == (dataset is None):
        raise click.UsageError("give an MCAP FILE or --dataset DIR")
    with _frames_bar(f"rendering {video}", enabled=video is not None and not as_json) as progress:
        kw = {"speed": speed, "video": video, "camera": camera, "overlay": overlay, "progress": progress}
        result = replay_mcap(path, **kw) if path else replay_dataset(dataset, episode, **kw)
    if as_json:
        _echo_json(result)
    else:
        _table("replay", [(k, v) for k, v in result.items()])


@main.command("plot")
@click.argument("path", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option("--out", default=None, type=click.Path(path_type=Path), help="PNG file (default FILE.png)")
def plot_cmd(path: Path, out: Path | None) -> None:
    """One figure of an episode: hand vs goal, gripper, object heights, wall hits, link gaps."""
    from democollect.plot import plot_episode

    out = out or path.with_suffix(".png")
    plot_episode(path, out)
    click.echo(str(out))


@main.command("recipes")
@_recipe_dirs_option
@click.option("--json", "as_json", is_flag=True)
def recipes_cmd(recipe_dirs: tuple[Path, ...], as_json: bool) -> None:
    """List the tasks --task can name: each one's recipe file and where it was found."""
    from democollect.recipes import RECIPES_ENV, available_recipes, recipe_search_path

    found = available_recipes(recipe_dirs)
    if as_json:
        _echo_json({
            "recipes": [{"name": r.name, "path": str(r.path), "origin": r.origin} for r in found],
            "search_path": [{"path": str(d), "origin": o} for d, o in recipe_search_path(recipe_dirs)],
        })
        return
    if not found:
        click.echo("no recipes found")
        return
    name_w = max(len(r.name) for r in found)
    origin_w = max(len(r.origin) for r in found)
    click.echo(f"{'task':<{name_w}}  {'origin':<{origin_w}}  file")
    for r in found:
        click.echo(f"{r.name:<{name_w}}  {r.origin:<{origin_w}}  {r.path}")
    click.echo(f"search order: --recipes DIR, ${RECIPES_ENV}, built-in; first match wins")


@main.command("calibrate")
@click.argument("image", type=click.Path(exists=True, dir_okay=False))
@click.option("--fx", type=float, required=True, help="focal length (px), from the camera's intrinsics")
@click.option("--fy", type=float, default=None, help="default: fx")
@click.option("--cx", type=float, required=True, help="principal point (px, OpenCV convention)")
@click.option("--cy", type=float, required=True)
@click.option("--cols", type=click.IntRange(min=1), required=True, help="tags per row of the board")
@click.option("--rows", type=click.IntRange(min=1), required=True)
@click.option("--tag-size", type=float, required=True, help="edge of a tag's black square (m)")
@click.option("--pitch", type=float, required=True, help="distance between tag centres (m)")
@click.option("--first-id", type=int, default=0, show_default=True)
@click.option("--json", "as_json", is_flag=True)
def calibrate_cmd(image: str, fx: float, fy: float | None, cx: float, cy: float, cols: int, rows: int,
                  tag_size: float, pitch: float, first_id: int, as_json: bool) -> None:
    """A camera's pose from one image of a tag board (board frame: first tag's centre, docs/vision.md)."""
    import cv2
    import numpy as np

    from democollect.vision.calibrate import TagBoard, board_pose
    from democollect.vision.tags import TagDetector

    bgr = cv2.imread(image, cv2.IMREAD_COLOR)
    if bgr is None:
        raise DemocollectError(f"{image}: not an image OpenCV can read")
    k = np.array([[fx, 0.0, cx], [0.0, fy if fy is not None else fx, cy], [0.0, 0.0, 1.0]])
    board = TagBoard(cols, rows, tag_size, pitch, first_id)
    result = board_pose(TagDetector().detect(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)), board, k)
    pose = result.camera_in_board
    out = {"camera_in_board": pose.to_list(), "tags_used": result.tags_used, "rms_px": result.rms_px}
    if as_json:
        _echo_json(out)
    else:
        _table("camera pose in the board frame", [
            ("position_m", [round(v, 4) for v in pose.position]),
            ("orientation_xyzw", [round(v, 5) for v in pose.orientation]),
            ("tags_used", result.tags_used), ("rms_px", round(result.rms_px, 3))])


# --- bench ---------------------------------------------------------------------------------


@main.group("bench")
def bench() -> None:
    """Benchmarks: each prints a table, or with --json machine-readable figures."""


def _bench_out(title: str, result: dict, as_json: bool) -> None:
    if as_json:
        _echo_json(result)
    else:
        _table(title, [(k, v) for k, v in result.items() if not isinstance(v, (list, dict))])


@bench.command("sim")
@_recipe_options
@click.option("--seconds", default=5.0, show_default=True, type=float, help="wall time to measure")
@click.option("--json", "as_json", is_flag=True)
def bench_sim_cmd(recipe: Recipe, seconds: float, as_json: bool) -> None:
    """Physics steps per second and real-time factor, headless."""
    from democollect.bench.sim_bench import bench_sim

    with _working("bench sim", seconds, enabled=not as_json):
        result = bench_sim(task=recipe, seconds=seconds)
    _bench_out("bench sim", result, as_json)


@bench.command("tracker")
@_recipe_options
@click.option("--frames", default=200, show_default=True, type=click.IntRange(min=1), help="rendered views")
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--json", "as_json", is_flag=True)
def bench_tracker_cmd(recipe: Recipe, frames: int, seed: int, as_json: bool) -> None:
    """AprilTag detection rate, pose error and speed on rendered sim views of the recipe's blocks."""
    from democollect.bench.tracker_bench import bench_tracker

    _bench_out("bench tracker", bench_tracker(recipe, frames=frames, seed=seed), as_json)


@bench.command("latency")
@click.option("--objects", default=4, show_default=True, type=click.IntRange(min=1))
@click.option("--rate", "rate_hz", default=90.0, show_default=True, type=float)
@click.option("--duration", default=20.0, show_default=True, type=float)
@click.option("--flood", is_flag=True, help="send as fast as the station answers")
@click.option("--objects-source", type=click.Choice(["truth", "vision"]), default="truth", show_default=True,
              help="vision: the tag tracker on a static camera's rendered images")
@click.option("--load", default=0, show_default=True, type=click.IntRange(min=0),
              help="busy processes to run beside the station and the headset for the whole run")
@click.option("--realtime", is_flag=True, help="run the station's loop thread at real-time priority")
@click.option("--json", "as_json", is_flag=True)
def bench_latency_cmd(objects: int, rate_hz: float, duration: float, flood: bool, objects_source: str, load: int,
                      realtime: bool, as_json: bool) -> None:
    """Simulated headset over loopback: rates, latencies, losses (beside the headset's own)."""
    from democollect.bench.latency_bench import bench_latency

    try:
        with _working("bench latency", duration, enabled=not as_json):
            result = bench_latency(objects=objects, rate_hz=rate_hz, duration_s=duration, flood=flood,
                                   objects_source=objects_source, load=load, realtime=realtime)
    except ValueError as err:  # a bad figure given on the command line
        raise DemocollectError(str(err)) from None
    _bench_out("bench latency", result, as_json)


@bench.command("pairing")
@click.option("--datagrams", default=20000, show_default=True, type=click.IntRange(min=1))
@click.option("--json", "as_json", is_flag=True)
def bench_pairing_cmd(datagrams: int, as_json: bool) -> None:
    """The receive path's cost per datagram with the pairing tag checked, beside without it."""
    from democollect.bench.pairing_bench import bench_pairing

    _bench_out("bench pairing", bench_pairing(datagrams=datagrams), as_json)


@bench.command("overload")
@click.option("--protocol", type=click.Choice(["v1", "openvr"]), default="v1", show_default=True,
              help="what the simulated headset speaks")
@click.option("--max", "max_objects", default=10_000, show_default=True, type=click.IntRange(min=1),
              help="stop at this many objects")
@click.option("--spawn-rate", default=4.0, show_default=True, type=click.FloatRange(min=0, min_open=True),
              help="blocks added a second (the paper: 4)")
@click.option("--rate", "rate_hz", default=90.0, show_default=True, type=click.FloatRange(min=0, min_open=True),
              help="the headset's frame rate (Hz)")
@click.option("--bandwidth", "bandwidth_bits", default=None, type=click.FloatRange(min=100_000),
              help="cap on what the station sends (bits/s; default: none)")
@click.option("--hold", "hold_s", default=3.0, show_default=True, type=click.FloatRange(min=1.0),
              help="seconds each measured count is held")
@click.option("--realtime", is_flag=True, help="run the station's loop and the headset at real-time priority")
@click.option("--record", "record_dir", default=None, type=click.Path(file_okay=False),
              help="record the run (every object's state each control tick) into an MCAP file in this folder")
@click.option("--json", "as_json", is_flag=True)
@click.option("--plot", "plot_png", default=None, type=click.Path(dir_okay=False), help="write a PNG of rate and pose age")
def bench_overload_cmd(protocol: str, max_objects: int, spawn_rate: float, rate_hz: float, bandwidth_bits: float | None,
                       hold_s: float, realtime: bool, record_dir: str | None, as_json: bool, plot_png: str | None) -> None:
    """The paper's overload test: random moving blocks added until --max, through the real link."""
    from democollect.bench.overload_bench import bench_overload, milestones_time_s

    try:
        with _working("bench overload", milestones_time_s(max_objects, spawn_rate, hold_s), enabled=not as_json):
            result = bench_overload(protocol=protocol, max_objects=max_objects, spawn_rate=spawn_rate,
                                    rate_hz=rate_hz, bandwidth_bits=bandwidth_bits, hold_s=hold_s,
                                    realtime=realtime, record_dir=record_dir)
    except ValueError as err:  # a bad figure given on the command line
        raise DemocollectError(str(err)) from None
    if plot_png:
        from democollect.bench.overload_plot import plot_overload

        plot_overload(result, plot_png)
    if as_json:
        _echo_json(result)
    else:
        _bench_out("bench overload", result, False)
        _table("per object count", [
            (str(c["objects"]), f"rate {c['rate_hz_mean']:.1f} Hz (1% low {c['rate_hz_p1_low']:.1f}, headset "
                           f"{c['headset_rate_hz_p1_low']:.1f}), refreshed {100 * c['refreshed_share']:.0f}%, "
                           f"{c['bytes_per_s'] * 8 / 1e6:.1f} Mbit/s, pose age p99 {_ms(c['pose_age_ms_p99'])} "
                           f"(near hand {_ms(c['pose_age_ms_p99_near_hand'])}), {c['control_ticks_per_s']:.1f} control "
                           f"ticks/s{_recorder_text(c)}")
            for c in result["counts"]])


def _recorder_text(count: dict) -> str:
    """The recording's share of a core at one count of bench overload, and the ticks it could write."""
    if "recorder_cpu_share" not in count:
        return ""
    capacity = count["recorder_capacity_ticks_per_s"]
    return (f", recorder {100 * count['recorder_cpu_share']:.0f}% of a core"
            + (f" (could write {capacity:.0f} ticks/s)" if capacity else ""))


def _ms(v: float | None) -> str:
    return "-" if v is None else f"{v:.0f} ms"


@bench.command("web")
@click.option("--objects", default=4, show_default=True, type=click.IntRange(min=1))
@click.option("--duration", default=20.0, show_default=True, type=float, help="seconds of each of the two runs")
@click.option("--json", "as_json", is_flag=True)
def bench_web_cmd(objects: int, duration: float, as_json: bool) -> None:
    """Round trip through the web headset page in headless Chromium, beside the UDP simulated headset's."""
    from democollect.bench.web_bench import bench_web

    with _working("bench web", 2 * duration, enabled=not as_json):
        result = bench_web(objects=objects, duration_s=duration)
    if as_json:
        _echo_json(result)
    else:
        rows = [(f"web {k}", v) for k, v in result["web"].items()]
        rows += [(f"udp {k}", v) for k, v in result["udp"].items()]
        rows += [(k, v) for k, v in result.items() if "ratio" in k]
        _table("bench web", rows)


@bench.command("faults")
@click.option("--loss", default=0.1, show_default=True, type=click.FloatRange(0.0, 0.9), help="datagrams dropped, each way")
@click.option("--reorder", default=0.05, show_default=True, type=click.FloatRange(0.0, 0.9),
              help="datagrams held back so that later ones overtake them")
@click.option("--duplicate", default=0.05, show_default=True, type=click.FloatRange(0.0, 0.9), help="datagrams sent twice")
@click.option("--delay-ms", default=2.0, show_default=True, type=click.FloatRange(min=0.0), help="one-way delay")
@click.option("--jitter-ms", default=4.0, show_default=True, type=click.FloatRange(min=0.0), help="plus uniform 0..jitter")
@click.option("--reorder-ms", default=30.0, show_default=True, type=click.FloatRange(min=0.0),
              help="how long a held-back datagram waits")
@click.option("--outage-every", default=8.0, show_default=True, type=click.FloatRange(min=0.0),
              help="mean seconds between blackouts of both ways (0: none)")
@click.option("--outage-ms", default=400.0, show_default=True, type=click.FloatRange(min=0.0), help="each blackout's length")
@click.option("--episodes", default=10, show_default=True, type=click.IntRange(min=1))
@click.option("--task", default="stack_blocks", show_default=True)
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--time-limit", type=float, default=None, help="seconds an episode may take (default: the recipe's)")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), default=None,
              help="keep the recordings here (default: a temporary folder)")
@click.option("--json", "as_json", is_flag=True)
def bench_faults_cmd(loss: float, reorder: float, duplicate: float, delay_ms: float, jitter_ms: float, reorder_ms: float,
                     outage_every: float, outage_ms: float, episodes: int, task: str, seed: int,
                     time_limit: float | None, out_dir: str | None, as_json: bool) -> None:
    """Scripted episodes recorded through a lossy relay (both ways); each file checked for stale goals and jumps."""
    from democollect.bench.faults_bench import bench_faults
    from democollect.link.fault_relay import FaultModel

    try:
        model = FaultModel(loss=loss, reorder=reorder, duplicate=duplicate, delay_s=delay_ms / 1000,
                           jitter_s=jitter_ms / 1000, reorder_delay_s=reorder_ms / 1000,
                           outage_every_s=outage_every if outage_ms > 0 else 0.0,
                           outage_s=outage_ms / 1000 if outage_every > 0 else 0.0)
        with _working("bench faults", enabled=not as_json):
            result = bench_faults(model, episodes=episodes, task=task, seed=seed, time_limit_s=time_limit,
                                  out_dir=Path(out_dir) if out_dir else None)
    except ValueError as err:
        raise DemocollectError(str(err)) from None
    _bench_out("bench faults", result, as_json)


@bench.command("fuzz")
@click.option("--count", default=100_000, show_default=True, type=click.IntRange(min=1), help="datagrams to send")
@click.option("--rate", "rate_hz", default=2000.0, show_default=True, type=click.FloatRange(min=1.0),
              help="at most this many a second")
@click.option("--protocol", type=click.Choice(["v1", "openvr"]), default="v1", show_default=True,
              help="what the real headset speaks (openvr: the station's text decoder reads every datagram)")
@click.option("--engine", type=click.Choice(["random", "hypothesis"]), default="random", show_default=True,
              help="who makes the datagrams: the mutations on a seeded PRNG, or hypothesis's engine (~10 ms each)")
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--insecure", is_flag=True, help="fuzz a station without pairing: every v1 datagram reaches the decoder")
@click.option("--json", "as_json", is_flag=True)
def bench_fuzz_cmd(count: int, rate_hz: float, protocol: str, engine: str, seed: int, insecure: bool,
                   as_json: bool) -> None:
    """Random and mutated datagrams of both protocols at a running station beside a headset: crashes, commands, rate."""
    try:
        import hypothesis  # noqa: F401 - the fuzzer's generator
    except ImportError:
        raise DemocollectError("bench fuzz needs hypothesis: pip install hypothesis (or democollect[dev])") from None
    from democollect.bench.fuzz_bench import bench_fuzz

    with _working("bench fuzz", enabled=not as_json):
        result = bench_fuzz(count=count, seed=seed, rate_hz=rate_hz, protocol=protocol, engine=engine,
                            insecure=insecure)
    _bench_out("bench fuzz", result, as_json)


@bench.command("record")
@click.option("--seconds", default=5.0, show_default=True, type=float)
@click.option("--json", "as_json", is_flag=True)
def bench_record_cmd(seconds: float, as_json: bool) -> None:
    """Recorder throughput, and the loop's rate with recording on versus off."""
    from democollect.bench.record_loop_bench import bench_record

    with _working("bench record", enabled=not as_json):
        result = bench_record(seconds=seconds)
    _bench_out("bench record", result, as_json)


@bench.command("export")
@click.option("--json", "as_json", is_flag=True)
def bench_export_cmd(as_json: bool) -> None:
    """Exported frames per second as multiples of real time, state only and with video."""
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    from democollect.bench.export_bench import bench_export

    with _working("bench export", enabled=not as_json):
        result = bench_export()
    _bench_out("bench export", result, as_json)


if __name__ == "__main__":
    sys.exit(main())
