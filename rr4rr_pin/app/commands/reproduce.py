"""``rr4rr reproduce``: every table and figure of the paper, ``results.json`` and ``report.html``."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..options import add_files, count, design_of
from ..output import print_now

NAME = "reproduce"
HELP = "regenerate every result of the paper (figures, results.json, report.html); --design adds its report"


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``reproduce``."""
    add_files(p)
    p.add_argument("--out", type=Path, default=Path("results"), help="output folder (default: results/)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument(
        "--jobs",
        type=count("--jobs", 1024),
        help="studies run side by side in this many processes (default: RR4RR_WORKERS, else the cores)",
    )


def run(args: argparse.Namespace) -> int:
    """The paper's studies on the robot (the paper's, or the file's), and the design's own section."""
    from ...balancing.linear import PAPER_ATTACHMENT
    from ...errors import ParameterError
    from ...files import OutputFolder
    from ...paper.design_study import DesignStudy
    from ...paper.report import reproduce
    from ...paper.studies import STUDIES
    from ...robot.model import Robot

    OutputFolder(args.out, "--out")  # refused before the robot is even built
    design = design_of(args, task=False)
    if args.params is not None and design.spring.attachment != PAPER_ATTACHMENT:
        raise ParameterError(
            f"--params {args.params}: reproduce runs the paper's studies with the paper's spring "
            "attachment; a [spring] table is used by tune, simulate, energy and map, not by reproduce "
            "(give a design file as --design for a report about its spring)"
        )
    source = args.design if args.design is not None else args.params
    robot = Robot(design.params()) if source is not None else None
    studies = list(STUDIES)
    if args.design is not None and design.tasks:
        studies.append((f"Your design: {args.design.name}", DesignStudy(design, args.design.name)))
    name = f"the robot of {source.name}" if source is not None else None

    def announce(report: Path, counts: dict[str, int]) -> None:
        print_now(
            f"wrote {report}: {counts['compared']} printed values compared, {counts['ok']} within "
            f"tolerance, {counts['explained']} explained, {counts['investigated']} investigated, "
            f"{counts['unexplained']} unexplained"
            + (f"; {counts['reference']} for reference only" if counts["reference"] else "")
        )

    reproduce(
        args.out,
        progress=False if args.quiet else None,
        robot=robot,
        name=name,
        studies=studies,
        jobs=args.jobs,
        announce=announce,
    )
    return 0
