"""Command line: ``python -m meshes sweep ...`` and ``python -m meshes import ...``.

Both write FILE.stl (metres, for LIGGGHTS and YADE's ymport.stl) and FILE.json with the
measured rake angle, width, frontal area at the working depth and triangle count, and exit
with status 2 and a one-line message on bad input.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys

from dempipe.geometry import GeometryError, SweepGeometry
from meshes.surface import MeshError
from meshes.tool import import_tool, make_sweep

DEFAULT_ELEMENT_SIZE_M = 0.02344  # the paper's smallest particle radius


def _common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", required=True, help="output STL path (metadata: same name .json)")
    parser.add_argument("--element-size-m", type=float, default=DEFAULT_ELEMENT_SIZE_M,
                        help="largest triangle edge (default: the smallest particle radius)")
    parser.add_argument("--depth-m", type=float, default=0.12,
                        help="working depth for the frontal area (default 0.12)")


def _sweep(args) -> dict:
    geometry = SweepGeometry(**{f.name: getattr(args, f.name) for f in dataclasses.fields(SweepGeometry)})
    return make_sweep(geometry, args.out, element_size=args.element_size_m, depth=args.depth_m)


def _import(args) -> dict:
    return import_tool(args.cad_file, args.out, element_size=args.element_size_m,
                       depth=args.depth_m, scale=args.scale, rotate_deg=args.rotate_deg,
                       translate_m=args.translate_m, reorient=args.reorient)


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="python -m meshes", description=__doc__,
                                  formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = top.add_subparsers(dest="command", required=True)
    sweep = commands.add_parser("sweep", help="parametric duck-foot sweep (meshes/sweep.py)")
    for field in dataclasses.fields(SweepGeometry):
        sweep.add_argument("--" + field.name.replace("_", "-"), dest=field.name, type=float,
                           default=field.default)
    _common(sweep)
    sweep.set_defaults(run=_sweep)
    cad = commands.add_parser("import", help="a STEP, IGES, BREP, STL or OBJ tool")
    cad.add_argument("cad_file")
    cad.add_argument("--scale", type=float, default=1.0, help="e.g. 0.001 for a file in mm")
    cad.add_argument("--rotate-deg", type=float, nargs=3, default=(0.0, 0.0, 0.0),
                     metavar=("RX", "RY", "RZ"), help="rotation about x, then y, then z")
    cad.add_argument("--translate-m", type=float, nargs=3, default=(0.0, 0.0, 0.0),
                     metavar=("DX", "DY", "DZ"))
    cad.add_argument("--reorient", action="store_true",
                     help="make triangle normals consistent (outward) instead of refusing")
    _common(cad)
    cad.set_defaults(run=_import)
    return top


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    try:
        meta = args.run(args)
    except (MeshError, GeometryError) as exc:
        print(f"meshes {args.command}: {exc}", file=sys.stderr)
        return 2
    print(json.dumps({k: meta[k] for k in ("rake_deg_measured", "width_m", "frontal_area_m2",
                                           "triangles")}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
