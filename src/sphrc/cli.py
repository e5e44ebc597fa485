"""Command line: ``sphrc run CASE.yaml -o OUT.nc``, ``sphrc reduced CASE.yaml -o OUT.nc``,
``sphrc specimen``, ``sphrc material PATH.yaml -o OUT.nc``, ``sphrc bench``."""

import argparse
import sys

import numba

UNSTABLE = 3  # exit code of a run that stopped as unstable (its history is written all the same)


def _guarded(what, path, build):
    """(build(), 0), or (None, 2) with a message naming ``path`` when a file cannot be read or
    the config is invalid."""
    from .config import ConfigError

    try:
        return build(), 0
    except OSError as err:
        print(f"sphrc: cannot read {err.filename or path}: {err.strerror}", file=sys.stderr)
    except ConfigError as err:
        print(f"sphrc: invalid {what} {path}: {err}", file=sys.stderr)
    return None, 2


def _run(args):
    import signal
    from pathlib import Path

    from .checkpoint import Checkpointer, CheckpointMismatch, RunInterrupted, remove_stale_parts
    from .config import load_yaml
    from .impact import ImpactSimulation, resolve_case_paths
    from .output import provenance, write_netcdf
    from .simulation import InstabilityError, Simulation

    raw, code = _guarded("case", args.case, lambda: load_yaml(args.case))
    if code:
        return code
    kind = args.kind if args.kind != "auto" else ("impact" if "specimen" in raw else "case")
    if kind == "impact":
        raw = resolve_case_paths(raw, args.case)
    how = "" if args.kind != "auto" else \
        f" (read as {'an impact case: it has' if kind == 'impact' else 'a case: it has no'} 'specimen'; --kind chooses)"
    sim, code = _guarded(f"case{how}", args.case, lambda: (ImpactSimulation if kind == "impact" else Simulation)(raw))
    if code:
        return code
    out = Path(args.output)
    remove_stale_parts(out.parent, out.name)  # left by a run killed while writing
    ckpt = Checkpointer(args.checkpoint_dir or f"{out}.checkpoint", sim.case, args.checkpoint_steps,
                        args.checkpoint_minutes * 60 if args.checkpoint_minutes else None)
    remove_stale_parts(ckpt.directory)
    p = sim.particles
    name = sim.case.get("name", "case")
    restarted = None
    if args.fresh:
        ckpt.clear()
    elif ckpt.latest() is not None:
        try:
            meta = ckpt.restore(sim, force=args.force_restart)
        except CheckpointMismatch as err:
            print(f"sphrc: {err}", file=sys.stderr)
            return 2
        restarted = meta["step"]
        print(f"sphrc: {name}: resuming from {ckpt.latest()} (step {meta['step']}, t = {meta['time']:.6e} s, "
              f"written with {meta['threads']} threads)", file=sys.stderr)
        if meta["threads"] != numba.get_num_threads():
            print(f"sphrc: {name}: now {numba.get_num_threads()} threads: the result may differ from an "
                  "uninterrupted run in the last bits", file=sys.stderr)
    if not args.quiet:
        print(f"sphrc: {name}: {p.n} particles, {sim.nl.pairs / p.n:.1f} neighbours per "
              f"particle, {numba.get_num_threads()} threads", file=sys.stderr)

    def request_checkpoint(signum, frame):
        ckpt.requested = True

    previous = signal.signal(signal.SIGTERM, request_checkpoint)
    status, code = "complete", 0
    try:
        sim.run(progress=not args.quiet, checkpointer=ckpt)
    except InstabilityError as err:
        status, code = f"unstable: {err}", UNSTABLE
        print(f"sphrc: {err}; the history up to t = {err.time:.6e} s is kept in {out}", file=sys.stderr)
    except RunInterrupted as err:
        print(f"sphrc: {name}: {err}; run the same command again to resume", file=sys.stderr)
        return 128 + signal.SIGTERM
    finally:
        signal.signal(signal.SIGTERM, previous)
    ds = sim.to_dataset()
    ds.attrs.update(provenance(sim.case, title=f"sphrc run: {name}", status=status, particles=p.n,
                               steps=sim.step_count, wall_time_s=round(sim.wall_time, 3),
                               restarted_from_step=-1 if restarted is None else restarted,
                               pair_interactions=sim.nl.pairs))  # an ImpactSimulation's dataset has the last four too
    write_netcdf(ds, out)
    if not args.keep_checkpoints:  # the output holds everything; an unstable run would stop at the same step again
        ckpt.clear()
    if args.vtk and "snapshot" in ds.coords:
        from .vtk import snapshots_from_dataset, write_series

        write_series(args.vtk, out.stem, snapshots_from_dataset(ds))
    return code


def _specimen(args):
    from .config import load_yaml
    from .output import provenance, write_netcdf
    from .plots import plot_specimen_layout
    from .specimen import build_specimen, specimen_dataset

    model, code = _guarded("specimen", args.specimen, lambda: build_specimen(
        args.specimen, load_yaml(args.materials)["materials"], args.spacing, args.model, args.smoothing_length_ratio))
    if code:
        return code
    print("\n".join(model.summary()))
    ds = specimen_dataset(model)
    ds.attrs.update(provenance(model.spec, title=f"sphrc specimen {model.spec['name']} ({model.model})"))
    write_netcdf(ds, args.output)
    if args.figure:
        plot_specimen_layout(model, args.figure)
    return 0


def _material(args):
    from .material_point import run_config
    from .output import provenance, write_netcdf

    result, code = _guarded("material path", args.path, lambda: run_config(args.path))
    if code:
        return code
    ds, cfg = result
    ds.attrs.update(provenance(cfg, title=f"sphrc material point: {cfg['material'].get('model')}"))
    write_netcdf(ds, args.output)
    return 0


def _reduced(args):
    from .config import load_yaml
    from .impact import resolve_case_paths
    from .output import provenance, write_netcdf
    from .reduced import run_case

    case, code = _guarded("case", args.case, lambda: resolve_case_paths(load_yaml(args.case), args.case))
    ds, code = (None, code) if code else _guarded("case", args.case, lambda: run_case(case))
    if code:
        return code
    ds.attrs.update(provenance(case, title=f"sphrc 2DOF model: {case.get('name', 'case')}"))
    write_netcdf(ds, args.output)
    print(f"sphrc: {case.get('name', 'case')} (2DOF): peak {float(ds.peak_midspan_displacement) * 1e3:.2f} mm at "
          f"{float(ds.time_to_peak_displacement) * 1e3:.2f} ms, residual "
          f"{float(ds.residual_midspan_displacement) * 1e3:.2f} mm, peak force {float(ds.peak_impact_force) / 1e3:.1f} kN")
    return 0


def _bench(args):
    from .bench import run_benchmark, run_reduced_benchmark

    if args.reduced:
        run_reduced_benchmark(cases=args.cases, figure=args.figure)
    else:
        run_benchmark(spacing=args.spacing, seconds=args.seconds, material=args.material)
    return 0


def main(argv=None):
    from . import __version__
    from .config import schema_default
    from .specimen import MODELS

    fmt = argparse.ArgumentDefaultsHelpFormatter
    parser = argparse.ArgumentParser(prog="sphrc", description=__doc__, formatter_class=fmt)
    parser.add_argument("--version", action="version", version=f"sphrc {__version__}")
    parser.add_argument("--threads", type=int, default=None, help="numba threads (default: all cores)")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run one case and write its histories to netCDF", formatter_class=fmt)
    run.add_argument("case", help="case YAML file")
    run.add_argument("--kind", choices=["auto", "impact", "case"], default="auto",
                     help="impact: a drop-weight case (impact.schema.yaml); case: a verification case "
                          "(case.schema.yaml); auto: impact if the file has a 'specimen' key")
    run.add_argument("-o", "--output", required=True, help="output netCDF file")
    run.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    run.add_argument("--vtk", metavar="DIR", help="also write the snapshots as a ParaView series in DIR")
    ck = run.add_argument_group("checkpoint and restart", "a run resumes from the latest checkpoint in its "
                                "checkpoint directory if there is one; they are removed when it completes")
    ck.add_argument("--checkpoint-dir", metavar="DIR", help="checkpoint directory (default: OUTPUT.checkpoint)")
    ck.add_argument("--checkpoint-steps", type=int, metavar="N", help="write a checkpoint every N steps")
    ck.add_argument("--checkpoint-minutes", type=float, metavar="M",
                    help="write a checkpoint every M minutes of wall-clock time")
    ck.add_argument("--fresh", action="store_true", help="delete existing checkpoints and start from t = 0")
    ck.add_argument("--force-restart", action="store_true",
                    help="resume even from a checkpoint of a different config or code version")
    ck.add_argument("--keep-checkpoints", action="store_true", help="keep the checkpoints of a finished run (complete or stopped as unstable)")
    run.set_defaults(func=_run)
    red = sub.add_parser("reduced", help="run the 2DOF model (weight + equivalent beam) of an impact case",
                         formatter_class=fmt)
    red.add_argument("case", help="impact case YAML file (as for run; its 'reduced' section holds the options)")
    red.add_argument("-o", "--output", required=True, help="output netCDF file")
    red.set_defaults(func=_reduced)
    spc = sub.add_parser("specimen", help="generate a specimen's particles, print a summary, draw the layout",
                         formatter_class=fmt)
    spc.add_argument("specimen", help="specimen YAML file")
    spc.add_argument("-o", "--output", required=True, help="output netCDF file of the particles")
    spc.add_argument("--materials", default="resources/materials.yaml", help="materials file")
    spc.add_argument("--spacing", type=float, default=0.025, help="particle spacing, m")
    spc.add_argument("--model", choices=MODELS, default=schema_default("impact", "model"), help="modelled part")
    spc.add_argument("--smoothing-length-ratio", type=float,
                     default=schema_default("case", "solver.smoothing_length_ratio"),
                     help="h / dx of the runs that will use these particles")
    spc.add_argument("--figure", help="layout figure (PNG or PDF)")
    spc.set_defaults(func=_specimen)
    mat = sub.add_parser("material", help="drive one material point along a strain path", formatter_class=fmt)
    mat.add_argument("path", help="material-point YAML file (material + path)")
    mat.add_argument("-o", "--output", required=True, help="output netCDF file")
    mat.set_defaults(func=_material)
    bench = sub.add_parser("bench", help="time steps of a ~20,000-particle elastic block", formatter_class=fmt)
    bench.add_argument("--spacing", type=float, default=0.005, help="particle spacing, m")
    bench.add_argument("--seconds", type=float, default=10.0, help="timed wall-clock seconds")
    bench.add_argument("--material", choices=["elastic", "concrete"], default="elastic",
                       help="material of the block")
    bench.add_argument("--reduced", action="store_true", help="time a 2DOF design sweep of S1616 instead")
    bench.add_argument("--cases", type=int, default=10_000, help="drops of the 2DOF sweep")
    bench.add_argument("--figure", help="with --reduced: draw the sweep's design chart (PNG)")
    bench.set_defaults(func=_bench)
    args = parser.parse_args(argv)
    if args.threads:
        numba.set_num_threads(args.threads)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
