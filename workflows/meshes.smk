# Tool meshes: one parametric sweep per rake angle and swept geometry (or the user's CAD file),
# and previews.
from dempipe.geometry import SweepGeometry
from meshes.preview import preview_in_bin, preview_tool
from meshes.tool import import_tool, make_sweep


rule sweep_mesh:
    output:
        stl=f"{OUT}/meshes/{{tool}}/sweep.stl",
        meta=f"{OUT}/meshes/{{tool}}/sweep.json",
    params:
        geometry=lambda wildcards: SweepGeometry(**PLAN.tools[wildcards.tool]),
        element_size=PLAN.element_size_m,
        depth=PLAN.deepest_m,
    log:
        f"{OUT}/logs/sweep_mesh/{{tool}}.log",
    run:
        logged(log[0], rule, make_sweep, params.geometry, output.stl, element_size=params.element_size, depth=params.depth)


rule cad_mesh:
    input:
        cad=lambda wildcards: CFG["tool"]["cad"]["file"],
    output:
        stl=f"{OUT}/meshes/cad/tool.stl",
        meta=f"{OUT}/meshes/cad/tool.json",
    params:
        cad=lambda wildcards: CFG["tool"]["cad"],
        element_size=PLAN.element_size_m,
        depth=PLAN.deepest_m,
    log:
        f"{OUT}/logs/cad_mesh.log",
    run:
        logged(
            log[0],
            rule,
            import_tool,
            input.cad,
            output.stl,
            element_size=params.element_size,
            depth=params.depth,
            scale=params.cad["scale"],
            rotate_deg=params.cad["rotate_deg"],
            translate_m=params.cad["translate_m"],
            reorient=params.cad["reorient"],
        )


rule figure_tool_mesh:
    input:
        stl=PLAN.tool_mesh,
    output:
        report(
            PLAN.figures["fig02_tool_mesh"],
            caption="report/fig02_tool_mesh.rst",
            category="Tool",
        ),
    log:
        f"{OUT}/logs/figure_tool_mesh.log",
    run:
        logged(log[0], rule, preview_tool, input.stl, output[0], title=PLAN.tool_title)


rule figure_tool_in_bin:
    input:
        stl=PLAN.tool_mesh,
    output:
        report(
            PLAN.figures["tool_in_bin"],
            caption="report/tool_in_bin.rst",
            category="Tool",
        ),
    params:
        bin=CFG["bin"],
        depth=PLAN.deepest_m,
    log:
        f"{OUT}/logs/figure_tool_in_bin.log",
    run:
        logged(
            log[0],
            rule,
            preview_in_bin,
            input.stl,
            output[0],
            bin_cfg=params.bin,
            depth=params.depth,
            title=f"{PLAN.tool_title} at {params.depth:g} m depth",
        )
