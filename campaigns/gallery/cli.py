"""neuroadapt gallery [--out DIR] [--workers N] [--scheduler ADDRESS] [--quick] [--resume]

Runs every paper's scenarios, baselines, envelope and ablation campaigns through the
campaign engine (a process pool of --workers processes, or a Dask cluster with
--scheduler ADDRESS, 'local' for a LocalCluster) and writes one offline page,
DIR/index.html with DIR/assets/ (default DIR: out/gallery).  --quick runs the short
form (fewer runs and campaign samples, stated on the page); --resume skips the runs
and campaign samples already in DIR's journals.
"""
import sys
from pathlib import Path


def _cmd_gallery(args) -> int:
    from neuroadapt.campaigns.gallery.build import build

    try:
        path = build(Path(args.out), workers=args.workers, scheduler=args.scheduler,
                     quick=args.quick, resume=args.resume)
    except KeyboardInterrupt:
        print("neuroadapt: interrupted; run again with --resume to finish", file=sys.stderr)
        return 130
    print(f"gallery: {path}")
    return 0


def add_parser(subparsers) -> None:
    """The ``gallery`` subcommand (called by neuroadapt.cli)."""
    import argparse

    p = subparsers.add_parser("gallery", help="every paper's claims beside our runs, on one offline page",
                              description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", metavar="DIR", default="out/gallery",
                   help="output folder (default out/gallery): index.html, assets/, runs/, campaigns/")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="worker processes (default: all cores)")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="run on a Dask cluster (tcp://host:8786), or 'local' for a LocalCluster")
    p.add_argument("--quick", action="store_true",
                   help="the short form (under 5 minutes on 2 cores); the page says what was cut")
    p.add_argument("--resume", action="store_true",
                   help="skip the runs and campaign samples already in DIR's journals")
    p.set_defaults(func=_cmd_gallery)
