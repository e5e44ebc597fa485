"""Checkpoint and restart of a run: the full particle, rigid-body, integrator and recorder
state in one ``.npz`` file, written atomically (temporary file, then rename), the latest
``keep`` kept.

A checkpoint carries the run's validated config and the code version (sphrc version and git
revision); restoring it into a run with a different config or code is refused, naming what
differs, unless forced. Restarting with the same thread count continues bit for bit: every
kernel is deterministic for a fixed thread count (static scheduling, see ``sphrc/__init__``).
"""

import json
import os
import tempfile
import time as wallclock
from pathlib import Path

import numpy as np
import yaml

from . import __version__
from .config import dump_yaml
from .history import SCALARS
from .output import git_revision

PARTICLE_FIELDS = ("u", "x", "v", "a", "stress", "F", "L", "J", "P", "state", "e_int", "w_av", "f_hg", "f_av",
                   "f_contact", "f_rebar", "bc_velocity")
HISTORY_LISTS = ("probe_displacement", "probe_velocity", "wall_force", "wall_impulse", "rigid_displacement",
                 "rigid_velocity", "section_force")


class CheckpointMismatch(RuntimeError):
    """A checkpoint that belongs to another config or code version."""


class RunInterrupted(RuntimeError):
    """A run stopped on request (SIGTERM) after writing a checkpoint."""


def _flatten(d, prefix=""):
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(_flatten(v, key + "."))
        else:
            out[key] = v
    return out


def config_differences(old, new):
    """Dotted keys whose values differ between two configs, as 'key: old -> new' lines."""
    a, b = _flatten(old), _flatten(new)
    return [f"{k}: {a.get(k, '(absent)')!r} -> {b.get(k, '(absent)')!r}"
            for k in sorted(set(a) | set(b)) if a.get(k, "(absent)") != b.get(k, "(absent)")]


class Checkpointer:
    """Checkpoints of one run in ``directory`` every ``every_steps`` steps and/or every
    ``every_seconds`` of wall-clock time."""

    def __init__(self, directory, config, every_steps=None, every_seconds=None, keep=2):
        self.directory = Path(directory)
        self.config = yaml.safe_load(dump_yaml(config))  # plain values, JSON-safe
        self.every_steps, self.every_seconds, self.keep = every_steps, every_seconds, int(keep)
        self._last_time = wallclock.monotonic()
        self._last_step = None
        self.code = {"sphrc_version": __version__, "git_revision": git_revision()}

    def files(self):
        """Checkpoint files, oldest first."""
        return sorted(self.directory.glob("checkpoint-*.npz"))

    def latest(self):
        files = self.files()
        return files[-1] if files else None

    requested = False  # set by a signal handler: checkpoint at the next step, then stop

    def due(self, sim):
        if self._last_step is None:
            self._last_step = sim.step_count
        if sim.step_count == 0:
            return False
        if self.requested:
            return True
        by_steps = self.every_steps and sim.step_count - self._last_step >= self.every_steps
        by_time = self.every_seconds and wallclock.monotonic() - self._last_time >= self.every_seconds
        return bool(by_steps or by_time)

    def save(self, sim):
        """Write the state of ``sim`` atomically, keeping the latest ``keep`` files."""
        self.directory.mkdir(parents=True, exist_ok=True)
        arrays = sim.checkpoint_state()
        meta = {"config": self.config, **self.code, "step": sim.step_count, "time": sim.time,
                "threads": int(arrays.pop("_threads"))}
        arrays["_meta"] = np.array(json.dumps(meta))
        path = self.directory / f"checkpoint-{sim.step_count:010d}.npz"
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=self.directory)
        try:
            with os.fdopen(fd, "wb") as fh:
                np.savez(fh, **arrays)
                fh.flush()
                os.fsync(fh.fileno())
            # make room first, so a kill at any moment leaves at most ``keep`` files and at
            # least ``keep - 1`` complete ones
            files = self.files()
            for old in files[:max(len(files) - self.keep + 1, 0)]:
                old.unlink(missing_ok=True)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        self._last_time, self._last_step = wallclock.monotonic(), sim.step_count
        return path

    def restore(self, sim, path=None, force=False):
        """Load the latest (or the given) checkpoint into ``sim``; returns its metadata."""
        path = Path(path) if path else self.latest()
        with np.load(path, allow_pickle=False) as data:
            meta = json.loads(str(data["_meta"]))
            problems = config_differences(meta["config"], self.config)
            problems += [f"{k}: {meta[k]!r} -> {v!r}" for k, v in self.code.items() if meta[k] != v]
            if problems and not force:
                raise CheckpointMismatch(
                    f"checkpoint {path} belongs to a different run; it differs in\n  " + "\n  ".join(problems)
                    + "\nstart afresh (--fresh) or accept it anyway (--force-restart)")
            sim.restore_state({k: data[k] for k in data.files if k != "_meta"})
        self._last_time, self._last_step = wallclock.monotonic(), sim.step_count
        return meta

    def clear(self):
        """Remove the checkpoints (after the run has written its output)."""
        for f in self.files():
            f.unlink(missing_ok=True)
        remove_stale_parts(self.directory)
        if self.directory.is_dir() and not any(self.directory.iterdir()):
            self.directory.rmdir()


def remove_stale_parts(directory, name="*"):
    """Delete temporary ``.NAME.*.part`` files a killed writer left in ``directory``."""
    directory = Path(directory)
    for f in directory.glob(f".{name}.*.part") if directory.is_dir() else []:
        f.unlink(missing_ok=True)


def history_arrays(history):
    """A History's samples as arrays (for a checkpoint)."""
    out = {"history_time": np.array(history.time, dtype=float)}
    for k in SCALARS:
        out[f"history_scalar_{k}"] = np.array(history.scalars[k])
    for k in HISTORY_LISTS:
        rows = getattr(history, k)
        names = {"probe": history.probe_names, "section": history.section_names}
        m = len(names.get(k.split("_")[0], history.wall_names))
        out[f"history_{k}"] = np.array(rows, dtype=float).reshape(len(rows), m, 3)
    return out


def restore_history(history, data):
    history.time = [float(t) for t in data["history_time"]]
    for k in SCALARS:
        history.scalars[k] = [v.item() for v in data[f"history_scalar_{k}"]]
    for k in HISTORY_LISTS:
        setattr(history, k, [row.copy() for row in data[f"history_{k}"]])
