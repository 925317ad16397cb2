"""What a validated config asks the workflow to make: its runs, their names and their files.

The workflow builds its plan once per parse (``calibration.first_round.keyed_plan``:
``Plan.from_config`` with the hash of each calibration's first-round inputs for its key); the
rule files read names and paths from it and hold no planning of their own. Every value is
derived from the config (and the keys from what it renders), so the plan is tested without
Snakemake. Runs are named by the parameters that make them
(``dempipe.naming.run_name``); the name maps back to the numbers.
"""

from __future__ import annotations

import functools
import hashlib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path

from dempipe.config import study_values
from dempipe.contact import mean_radius
from dempipe.naming import run_name
from dempipe.render import templates_sha256
from dempipe.sweep import (GRID, bed_config, bed_name, condition_config, reference,
                           study_conditions, tool_name)
from dempipe.virtual_tests import (CELL_PARTICLES, CELL_TIMESTEP, ENGINE_SPECIMENS, TESTS,
                                   YADE_BOX_CHECKS, YADE_STOP, calibration_test, section_of,
                                   size_study_tests)

ENGINES = ("yade", "liggghts")
# the file a finished specimen of each virtual test leaves
SPECIMEN_RESULT = {"yade_triaxial": "summary.json", "liggghts_shear_box": "shear.txt",
                   "liggghts_triaxial": "curve.txt", "yade_shear_box": "shear.csv"}
# What each engine's calibration depends on besides its test's own section: two configs that
# agree on these (and on the resolved target) share one calibration, made once under
# results/calibrations/.
CALIBRATION_SECTIONS = {
    "yade": ("seed", "particles", "contact", "bond", "calibration"),
    "liggghts": ("seed", "particles", "contact", "liggghts_soil", "fill", "calibration"),
}
# the template of each calibration test: its text, and that of every template it includes,
# is part of the calibration's key, so a changed deck is calibrated anew
CALIBRATION_TEMPLATES = {"yade_triaxial": "yade/triaxial.py.j2",
                         "liggghts_shear_box": "liggghts/shear_box.in.j2",
                         "liggghts_triaxial": "liggghts/triaxial.in.j2"}
# calibration keys that steer the YADE loop alone: a change to one leaves the LIGGGHTS soil
YADE_LOOP_KEYS = ("start", "friction_min", "friction_max", "bond_strength_scale_min",
                  "bond_strength_scale_max", ENGINE_SPECIMENS["yade"])
# limits that only validate a config: a change to one runs nothing differently
CHECK_ONLY_KEYS = ("max_inertial_number",)
CALIBRATIONS = "results/calibrations"
FIGURE_NAMES = ("fig02_tool_mesh", "tool_in_bin", "fig05_shear_box", "fig06_stress_strain",
                "fig07_specimen_bonds", "fig08_mohr_circles", "fig09_pass_3d",
                "fig10_force_network", "fig11_draft_validation", "fig12_draft_speeds",
                "fig13_draft_rake", "fig14_draft_surface")


# The summary's and the report's named inputs carry their figures and provenance records
# under these prefixes, so the builders take Snakemake's inputs as they are.
FIGURE, PROVENANCE = "figure ", "provenance "


def prefixed(inputs, prefix: str) -> dict[str, str]:
    """The named inputs under ``prefix``, by the rest of their names."""
    return {key[len(prefix):]: value for key, value in inputs.items() if key.startswith(prefix)}


def particle_counts(config: dict, test: str) -> list[int]:
    """The specimen sizes a test is run at in the size study (none without its section, or
    for a test it leaves out)."""
    if test not in size_study_tests(config):
        return []
    own = section_of(config, test)["specimen_particles"]
    return [round(f * own) for f in config["size_study"]["particle_factors"]]


def calibration_specimens(config: dict, engine: str) -> int | list[int]:
    """Specimens per stress in an engine's calibration: its own counts where given, one per
    stress of its test (most at the ends of the stress range, which fix phi), else the
    shared count."""
    calibration = config["calibration"]
    return calibration.get(ENGINE_SPECIMENS[engine], calibration["specimens_per_stress"])


def specimens(config: dict, test: str, particles: int | None = None,
              per_stress: int | list[int] | None = None) -> dict[str, dict]:
    """Specimen name -> its stress, seed and particle count. Names are stress/seed
    (``sigma3_pa~1000/seed~1``), under ``particles~N/`` unless N is the config's own count,
    so the config's size shares its runs with the calibration's iteration 0. ``per_stress``
    seeds at each stress (one count for all, or one per stress), by default
    calibration.specimens_per_stress."""
    _, section, stresses, stress_key = TESTS[test]
    own = section_of(config, test)["specimen_particles"]
    particles = own if particles is None else particles
    prefix = "" if particles == own else run_name(particles=particles) + "/"
    first = config["seed"]
    counts = per_stress or config["calibration"]["specimens_per_stress"]
    if isinstance(counts, int):
        counts = [counts] * len(config[section][stresses])
    return {f"{prefix}{run_name(**{stress_key: stress})}/{run_name(seed=seed)}":
            {"stress": stress, "seed": seed, "particles": particles}
            for stress, count in zip(config[section][stresses], counts)
            for seed in range(first, first + count)}


def sized(section: dict, specimen: dict) -> dict:
    """A virtual test's config section at one specimen's particle count."""
    return {**section, "specimen_particles": specimen["particles"]}


def calibration_key(config: dict, engine: str, target: dict, first_round: str) -> str:
    """12 hex digits of the SHA-256 of what the engine's calibration depends on: its config
    sections (its test's among them), its target, its test's templates and the hash of the
    inputs its first round renders (``calibration.first_round``)."""
    def kept(section, values):
        if not isinstance(values, dict):
            return values
        left_out = CHECK_ONLY_KEYS + {("liggghts", "calibration"): YADE_LOOP_KEYS,
                                      ("yade", "calibration"): (ENGINE_SPECIMENS["liggghts"],),
                                      ("yade", "triaxial"): (CELL_PARTICLES, CELL_TIMESTEP),
                                      ("liggghts", "triaxial"): (YADE_STOP,),
                                      ("liggghts", "shear_box"): (YADE_STOP, YADE_BOX_CHECKS)
                                      }.get((engine, section), ())
        return {key: value for key, value in values.items() if key not in left_out}

    test = calibration_test(config, engine)
    basis = {section: kept(section, config[section])
             for section in (*CALIBRATION_SECTIONS[engine], TESTS[test][1]) if section in config}
    text = json.dumps({**basis, "target": target, "first_round": first_round,
                       "templates": templates_sha256(CALIBRATION_TEMPLATES[test])},
                      sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def calibration_stage(test: str) -> str:
    """The provenance stage of a calibration test's runs: "yade triaxial", "liggghts shear
    box" or "liggghts triaxial", then the iteration and the specimen."""
    return test.replace("_", " ")


def _alternatives(names) -> str:
    return "|".join(re.escape(name) for name in names)


@dataclass(frozen=True)
class Plan:
    """The runs of one config, with outputs under ``out``; ``target``: the calibration
    target resolved (``calibration.targets.resolve_target``); ``first_round``: each engine's
    hash of the inputs its calibration's iteration 0 renders, which its calibration's key
    holds (``calibration.first_round.keyed_plan`` sets it; without it a plan names no
    calibration files)."""

    cfg: dict
    out: str
    target: dict = field(default_factory=dict)
    first_round: dict = field(default_factory=dict)

    @classmethod
    def from_config(cls, cfg: dict, *, out: str, target: dict | None = None) -> Plan:
        return cls(cfg, out, target or {})

    # ---- calibration: specimens of the virtual tests
    @functools.cached_property
    def calibration_tests(self) -> dict[str, str]:
        return {engine: calibration_test(self.cfg, engine) for engine in ENGINES}

    def calibration_kind(self, engine: str) -> str:
        """How an engine's calibration reads its peaks: ``triaxial`` or ``shear_box``."""
        return TESTS[self.calibration_tests[engine]][1]

    @functools.cached_property
    def pressures(self) -> dict[str, float]:
        return {run_name(sigma3_pa=p): p for p in self.cfg["triaxial"]["confining_pressures_pa"]}

    @functools.cached_property
    def normal_stresses(self) -> dict[str, float]:
        return {run_name(sigma_n_pa=s): s for s in self.cfg["shear_box"]["normal_stresses_pa"]}

    @functools.cached_property
    def specimens(self) -> dict[str, dict[str, dict]]:
        """Each engine's calibration specimens: every stress at each packing seed."""
        return {engine: specimens(self.cfg, test, per_stress=calibration_specimens(self.cfg, engine))
                for engine, test in self.calibration_tests.items()}

    @functools.cached_property
    def first_specimen(self) -> dict[str, str]:
        """Stress name -> its first seed's specimen, the one the figures show."""
        seed = run_name(seed=self.cfg["seed"])
        return {name: f"{name}/{seed}" for name in (*self.pressures, *self.normal_stresses)}

    @property
    def shown_curves(self) -> list[str]:
        """Fig. 6's triaxial curves (first seed at each pressure), inside an iteration folder."""
        return [f"{self.first_specimen[name]}/curve.csv" for name in self.pressures]

    @property
    def shown_specimen_files(self) -> list[str]:
        """Fig. 7's specimen, at the highest pressure (the most bonds break there)."""
        specimen = self.first_specimen[list(self.pressures)[-1]]
        return [f"{specimen}/spheres.csv", f"{specimen}/bonds.csv"]

    @functools.cached_property
    def size_specimens(self) -> dict[str, dict[int, dict[str, dict]]]:
        """The size study: test -> particle count -> specimens. The triaxial and LIGGGHTS
        specimens run as their calibration's iteration 0, the YADE box's as shear_box/start/."""
        return {test: {n: specimens(self.cfg, test, n) for n in particle_counts(self.cfg, test)}
                for test in TESTS}

    @functools.cached_property
    def specimen_info(self) -> dict[str, dict[str, dict]]:
        """Every specimen an engine's calibration rules can make, by name."""
        return {engine: {name: info
                         for runs in (self.specimens[engine], *self.size_specimens[test].values())
                         for name, info in runs.items()}
                for engine, test in self.calibration_tests.items()}

    @functools.cached_property
    def box_checks(self) -> dict[str, dict]:
        """The YADE box's check of the calibrated material: every normal stress at
        shear_box.yade_check_specimens_per_stress seeds."""
        return specimens(self.cfg, "yade_shear_box",
                         per_stress=self.cfg["shear_box"][YADE_BOX_CHECKS])

    @functools.cached_property
    def box_runs(self) -> dict[str, dict]:
        """YADE shear boxes: the check of the calibrated material and the size study's on the
        starting soil (``start/...``)."""
        starts = {f"start/{name}": info
                  for runs in self.size_specimens["yade_shear_box"].values()
                  for name, info in runs.items()}
        return {**self.box_checks, **starts}

    def specimen_setup(self, engine: str, specimen: str) -> dict:
        """What rendering a calibration specimen takes, besides its seed and micro-parameters
        (``calibration.triaxial.run_triaxial``, ``calibration.shear_box.run_liggghts_shear_box``,
        ``calibration.liggghts_triaxial.run_liggghts_triaxial``)."""
        info, cfg = self.specimen_info[engine][specimen], self.cfg
        if engine == "yade":
            return {"particles": cfg["particles"], "contact": cfg["contact"], "bond": cfg["bond"],
                    "triaxial": sized(cfg["triaxial"], info), "pressure": info["stress"]}
        if self.calibration_tests[engine] == "liggghts_triaxial":
            return self._cell_setup(sized(cfg["triaxial"], info), info["stress"])
        return {"particles": cfg["particles"], "contact": cfg["contact"],
                "liggghts_soil": cfg["liggghts_soil"], "shear_box": sized(cfg["shear_box"], info),
                "fill": cfg["fill"], "normal_stress": info["stress"]}

    def box_setup(self, box_run: str) -> dict:
        """What rendering a YADE shear box takes (``calibration.shear_box.run_shear_box``)."""
        info, cfg = self.box_runs[box_run], self.cfg
        return {"particles": cfg["particles"], "contact": cfg["contact"], "bond": cfg["bond"],
                "shear_box": sized(cfg["shear_box"], info), "triaxial": cfg["triaxial"],
                "normal_stress": info["stress"]}

    @functools.cached_property
    def liggghts_triaxial_runs(self) -> dict[str, dict]:
        """The bin's soil in the triaxial cell (the check of calibration/liggghts_triaxial.py):
        every confining pressure at liggghts_triaxial.specimens_per_stress seeds; on a soil
        calibrated in the cell, seeds its calibration did not use."""
        first = self.cfg["seed"]
        if self.calibration_tests["liggghts"] == "liggghts_triaxial":
            first = 1 + max(info["seed"] for info in self.specimens["liggghts"].values())
        seeds = range(first, first + self.cfg["liggghts_triaxial"]["specimens_per_stress"])
        return {f"{name}/{run_name(seed=seed)}": {"stress": pressure, "seed": seed}
                for name, pressure in self.pressures.items() for seed in seeds}

    def liggghts_triaxial_setup(self, run: str) -> dict:
        """What rendering one of them takes (``calibration.liggghts_triaxial``)."""
        return self._cell_setup(section_of(self.cfg, "liggghts_triaxial"),
                                self.liggghts_triaxial_runs[run]["stress"])

    def _cell_setup(self, triaxial: dict, pressure: float) -> dict:
        """A LIGGGHTS cell's setup, the check's or a calibration specimen's."""
        cfg = self.cfg
        return {"particles": cfg["particles"], "contact": cfg["contact"],
                "liggghts_soil": cfg["liggghts_soil"], "triaxial": triaxial, "fill": cfg["fill"],
                "pressure": pressure}

    def liggghts_triaxial_files(self, leaf: str) -> list[str]:
        return [f"{self.out}/liggghts_triaxial/{name}/{leaf}" for name in self.liggghts_triaxial_runs]

    def bed_setup(self, bed: str) -> dict:
        """What filling and correcting a bed take (``soil_bin.bed``)."""
        config = self.beds[bed]["config"]
        return {"particles": config["particles"], "contact": config["contact"],
                "soil": config["soil"], "bin_cfg": self.cfg["bin"], "fill": config["fill"]}

    def calibration_key(self, engine: str) -> str:
        return calibration_key(self.cfg, engine, self.target, self.first_round[engine])

    def calibration_dir(self, engine: str) -> str:
        """Shared by every config with the same calibration key: made once, reused."""
        return f"{CALIBRATIONS}/{engine}/{self.calibration_key(engine)}"

    def material(self, engine: str) -> str:
        return f"{self.calibration_dir(engine)}/material.json"

    def iteration_dir(self, engine: str, n) -> str:
        return f"{self.calibration_dir(engine)}/iter{n}"

    def specimen_files(self, engine: str, iteration, leaf: str) -> dict[str, str]:
        """Specimen name -> one file of it, for every calibration specimen of an iteration."""
        folder = self.iteration_dir(engine, iteration)
        return {name: f"{folder}/{name}/{leaf}" for name in self.specimens[engine]}

    def previous_fits(self, engine: str, iteration) -> list[str]:
        return [f"{self.iteration_dir(engine, n)}/fit.json" for n in range(int(iteration))]

    def iteration_limit(self, engine: str) -> int:
        limit = self.cfg["calibration"]["max_iterations"]
        if engine == "liggghts":
            return self.cfg["liggghts_soil"].get("max_iterations", limit)
        return limit

    def box_micro(self, box_run: str) -> str:
        """The micro-parameters a YADE box runs on: the starting or the calibrated ones."""
        if box_run.startswith("start/"):
            return f"{self.iteration_dir('yade', 0)}/micro.json"
        return self.material("yade")

    def shear_curves(self) -> dict[str, str]:
        """The YADE shear box check's curves, by run name."""
        return {name: f"{self.out}/shear_box/{name}/shear.csv" for name in self.box_checks}

    def shear_curves_by_stress(self) -> dict[float, str]:
        """The check's first seed at each normal stress, the curves the figures show."""
        return {stress: f"{self.out}/shear_box/{self.first_specimen[name]}/shear.csv"
                for name, stress in self.normal_stresses.items()}

    def model_sections(self, engine: str) -> dict[str, dict]:
        """The config sections an engine's calibrated model is built from."""
        keys = {"yade": ("particles", "contact", "bond"), "liggghts": ("contact", "liggghts_soil")}
        return {key: self.cfg[key] for key in keys[engine]}

    def size_runs(self, test: str, particles) -> list[tuple[float, int, str]]:
        """(stress, packing seed, result file) of every specimen of one test and size in the
        size study."""
        folder = {"yade_triaxial": self.iteration_dir("yade", 0),
                  "liggghts_shear_box": self.iteration_dir("liggghts", 0),
                  "liggghts_triaxial": self.iteration_dir("liggghts", 0),
                  "yade_shear_box": f"{self.out}/shear_box/start"}[test]
        return [(info["stress"], info["seed"], f"{folder}/{name}/{SPECIMEN_RESULT[test]}")
                for name, info in self.size_specimens[test][int(particles)].items()]

    def size_factor(self, test: str, particles) -> float:
        """A size-study specimen's particle count as a multiple of its test's own."""
        return round(int(particles) / section_of(self.cfg, test)["specimen_particles"], 6)

    def size_run_provenance(self, test: str, particles) -> list[str]:
        """The provenance record beside each of ``size_runs``' result files."""
        return [str(Path(path).with_name("provenance.json"))
                for *_, path in self.size_runs(test, particles)]

    @functools.cached_property
    def size_fits(self) -> list[str]:
        return [f"{self.out}/size_study/{test}/particles~{n}/fit.json"
                for test, sizes in self.size_specimens.items() for n in sizes]

    @functools.cached_property
    def size_study_outputs(self) -> dict[str, str]:
        """The size study's table and verdicts, for the summary and the report."""
        if "size_study" not in self.cfg:
            return {}
        return {"size_study_table": f"{self.out}/size_study/size_study.csv",
                "size_study_summary": f"{self.out}/size_study/size_study.json"}

    # ---- the study: tools, beds, passes
    @property
    def study(self) -> dict:
        return self.cfg["study"]

    @functools.cached_property
    def conditions(self) -> dict[str, dict]:
        """Passes by name: rake_deg~B/speed_m_s~V/depth_m~D, then any swept parameter by the
        last part of its key path (.../wing_span_m~0.25)."""
        return {run_name(**c): c for c in study_conditions(self.study)}

    @functools.cached_property
    def reference(self) -> dict:
        """The swept values the paper's figures (Figs. 11-14) are drawn at."""
        return reference(self.study)

    @property
    def swept(self) -> list[str]:
        return list(self.reference)

    @functools.cached_property
    def deepest_m(self) -> float:
        return max(study_values(self.study, "depth_m"))

    @property
    def element_size_m(self) -> float:
        return self.cfg["tool"].get("element_size_m", self.cfg["particles"]["radius_min_m"])

    @property
    def has_cad(self) -> bool:
        return "cad" in self.cfg["tool"]

    @property
    def _own_tool(self) -> dict:
        """The config's own tool (Fig. 2): its rake at the swept geometry's first values."""
        return {"rake_deg": self.cfg["tool"]["geometry"]["rake_deg"], **self.reference}

    @functools.cached_property
    def tools(self) -> dict[str, dict]:
        """One parametric sweep per rake angle and swept geometry, and the config's own tool."""
        return {tool_name(self.study, c): {**condition_config(self.cfg, c)["tool"]["geometry"],
                                          "rake_deg": c["rake_deg"]}
                for c in (self._own_tool, *self.conditions.values())}

    def sweep_mesh(self, tool: str) -> str:
        return f"{self.out}/meshes/{tool}/sweep.stl"

    @functools.cached_property
    def tool_mesh(self) -> str:
        """The mesh of Fig. 2: the user's CAD tool, or the config's own sweep."""
        if self.has_cad:
            return f"{self.out}/meshes/cad/tool.stl"
        return self.sweep_mesh(tool_name(self.study, self._own_tool))

    @property
    def tool_title(self) -> str:
        if self.has_cad:
            return f"tool from {Path(self.cfg['tool']['cad']['file']).name}"
        return f"duck-foot sweep, rake {self.cfg['tool']['geometry']['rake_deg']:g} deg"

    @functools.cached_property
    def meshes(self) -> list[str]:
        return [self.tool_mesh] if self.has_cad else [self.sweep_mesh(t) for t in self.tools]

    def pass_mesh(self, condition: str) -> str:
        """The mesh a pass uses: the CAD tool, or the sweep of its rake angle and geometry."""
        if self.has_cad:
            return self.tool_mesh
        return self.sweep_mesh(tool_name(self.study, self.conditions[condition]))

    def pass_config(self, condition: str) -> dict:
        """The config of a pass's condition, its swept values in place."""
        return condition_config(self.cfg, self.conditions[condition])

    def pass_setup(self, condition: str) -> dict:
        """What placing the tool and rendering the deck of a pass of ``condition`` take
        (``soil_bin.passes.run_pass``): the pass ends two of its largest diameters short of
        the far wall, and the tool starts one largest radius clear of the spheres."""
        config = self.pass_config(condition)
        radius = config["particles"]["radius_max_m"]
        return {"bin_cfg": self.cfg["bin"], "depth": self.conditions[condition]["depth_m"],
                "gap": radius, "particles": config["particles"], "contact": config["contact"],
                "fill": config["fill"], "passes": self.cfg["passes"],
                "speed": self.conditions[condition]["speed_m_s"], "end_clearance": 2 * radius}

    def mean_diameter_m(self, condition: str) -> float:
        """The bin's mean sphere diameter in a pass of ``condition`` (radius_scale applied)."""
        particles = self.pass_config(condition)["particles"]
        return 2 * mean_radius(particles["radius_min_m"], particles["radius_max_m"],
                               particles["size_classes"])

    def _seeds(self, count: int) -> dict[str, int]:
        first = self.cfg["seed"]
        return {run_name(seed=s): s for s in range(first, first + count)}

    @functools.cached_property
    def replicates(self) -> dict[str, int]:
        """The grid's packing seeds by name (study.replicates); the figures and the summary
        use the first."""
        return self._seeds(self.study["replicates"])

    @property
    def first_replicate(self) -> str:
        return next(iter(self.replicates))

    def condition_replicates(self, condition: str) -> dict[str, int]:
        """The beds a condition's passes run on: the validation condition (at every swept
        value) has its own count when study.validation.replicates is given, so its interval
        can narrow without running the whole grid on more beds."""
        validation = self.study.get("validation", {})
        at_validation = all(self.conditions[condition][key] == validation.get(key) for key in GRID)
        if at_validation and "replicates" in validation:
            return self._seeds(validation["replicates"])
        return self.replicates

    @functools.cached_property
    def passes(self) -> list[tuple[str, str]]:
        """Every pass as (condition, replicate)."""
        return [(name, replicate) for name in self.conditions
                for replicate in self.condition_replicates(name)]

    @functools.cached_property
    def seeds(self) -> dict[str, int]:
        """The packing seed of every replicate name any pass uses."""
        return {replicate: seed for name in self.conditions
                for replicate, seed in self.condition_replicates(name).items()}

    @functools.cached_property
    def beds(self) -> dict[str, dict]:
        """One settled bed per packing seed and swept soil or particles value, with the config
        it is settled with: [bulk_density_kg_m3~R/]seed~S."""
        runs = [(self.reference, seed) for seed in self.replicates.values()]
        runs += [(self.conditions[name], self.seeds[replicate]) for name, replicate in self.passes]
        return {bed_name(self.study, c, seed): {"seed": seed, "config": bed_config(self.cfg, c)}
                for c, seed in runs}

    def bed_dir(self, bed: str, step: str = "corrected") -> str:
        return f"{self.out}/soil_bin/{bed}/{step}"

    def pass_bed(self, condition: str, replicate: str) -> str:
        """The folder of the settled bed a pass starts from."""
        return self.bed_dir(bed_name(self.study, self.conditions[condition],
                                     self.seeds[replicate]))

    @functools.cached_property
    def bed_packings(self) -> list[str]:
        """The density-corrected beds' packings; the reference soil's first is reported."""
        return [f"{self.bed_dir(bed)}/packing.json" for bed in self.beds]

    def pass_dir(self, condition: str, replicate: str | None = None) -> str:
        return f"{self.out}/passes/{condition}/{replicate or self.first_replicate}"

    # ---- which passes the figures show
    @functools.cached_property
    def validation(self) -> str:
        """Fig. 11: the validation pass, or the first grid condition without one."""
        chosen = self.study.get("validation", study_conditions(self.study)[0])
        return run_name(**{**{key: chosen[key] for key in GRID}, **self.reference})

    @property
    def speed_depth_m(self) -> float:
        """Fig. 12's depth: the grid's deepest."""
        return max(self.study["depth_m"])

    @property
    def speed_rake_deg(self) -> float:
        """Fig. 12's rake: the grid's nearest the tool's."""
        own = self.cfg["tool"]["geometry"]["rake_deg"]
        return min(self.study["rake_deg"], key=lambda r: abs(r - own))

    @functools.cached_property
    def speed_series(self) -> dict[float, str]:
        """Fig. 12: every speed at that depth and rake."""
        return {v: run_name(rake_deg=self.speed_rake_deg, speed_m_s=v,
                            depth_m=self.speed_depth_m, **self.reference)
                for v in self.study["speed_m_s"]}

    @property
    def sweep_speed_m_s(self) -> float:
        """Fig. 15's speed (study.sweep): the grid's nearest the validation speed."""
        speeds = self.study["speed_m_s"]
        validation = self.study.get("validation", {}).get("speed_m_s", speeds[0])
        return min(speeds, key=lambda v: abs(v - validation))

    def condition_label(self, condition: str) -> str:
        c = self.conditions[condition]
        swept = "".join(f", {key} {c[key]:g}" for key in self.swept)
        return f"rake {c['rake_deg']:g} deg, {c['speed_m_s']:g} m/s, {c['depth_m']:g} m deep{swept}"

    @functools.cached_property
    def figures(self) -> dict[str, str]:
        names = [*FIGURE_NAMES,
                 # draft against each swept parameter, when the study sweeps any
                 *(["fig15_draft_sweep"] if self.study.get("sweep") else []),
                 # c and phi against specimen size, when the config has a size study
                 *(["size_study"] if "size_study" in self.cfg else [])]
        return {name: f"{self.out}/figures/{name}.png" for name in names}

    # ---- what the whole run delivers
    def final_outputs(self) -> list[str]:
        # The bin and the calibration are independent: asking for both lets them run side by
        # side before the summary, which waits for the calibration's checkpoints.
        return [*self.bed_packings, *(self.material(e) for e in ENGINES), *self.meshes,
                f"{self.out}/passes/draft.csv", f"{self.out}/liggghts_triaxial/fit.json",
                *self.figures.values(),
                f"{self.out}/summary.json", f"{self.out}/report.html"]

    def provenance_records(self, fits: dict[str, list[str]]) -> dict[str, str]:
        """Provenance of every engine run by stage name; ``fits``: engine -> the fit.json of
        each calibration iteration run."""
        records = {}
        for bed in self.beds:
            records[f"fill_bin {bed}"] = f"{self.bed_dir(bed, 'fill')}/provenance.json"
            records[f"densify_bin {bed}"] = f"{self.bed_dir(bed)}/provenance.json"
        for engine, test in self.calibration_tests.items():
            for fit in fits[engine]:
                folder = Path(fit).parent
                for name in self.specimens[engine]:
                    records[f"{calibration_stage(test)} {folder.name} {name}"] = str(folder / name / "provenance.json")
        for name in self.box_checks:
            records[f"yade shear box {name}"] = f"{self.out}/shear_box/{name}/provenance.json"
        for name in self.liggghts_triaxial_runs:
            records[f"liggghts triaxial check {name}"] = f"{self.out}/liggghts_triaxial/{name}/provenance.json"
        for name, replicate in self.passes:
            records[f"pass {name} {replicate}"] = f"{self.pass_dir(name, replicate)}/provenance.json"
        return records

    def analysis_files(self) -> dict[str, str]:
        """The study's tables that both the summary and the report read."""
        return {"drafts": f"{self.out}/passes/draft.csv",
                "fit": f"{self.out}/analysis/draft_fit.json",
                "effects": f"{self.out}/analysis/effects.json",
                "measured_summary": f"{self.out}/analysis/measured_comparison.json"}

    def summary_inputs(self, fits: dict[str, list[str]]) -> dict[str, str]:
        """The summary's named inputs; ``analysis.summary`` reads them by these names."""
        return {"packing": self.bed_packings[0],
                "yade_material": self.material("yade"),
                "liggghts_material": self.material("liggghts"),
                "shear_fit": f"{self.out}/shear_box/fit.json",
                "liggghts_triaxial_fit": f"{self.out}/liggghts_triaxial/fit.json",
                **self.analysis_files(), **self._figure_inputs(), **self.size_study_outputs,
                **{PROVENANCE + stage: path for stage, path in self.provenance_records(fits).items()}}

    def report_inputs(self) -> dict[str, str]:
        """The report's named inputs; ``analysis.report`` reads them by these names."""
        return {"summary": f"{self.out}/summary.json",
                **{f"history_{e}": f"{self.calibration_dir(e)}/history.csv" for e in ENGINES},
                **{f"material_{e}": self.material(e) for e in ENGINES},
                **self.analysis_files(),
                "analytic": f"{self.out}/analysis/analytic_comparison.csv",
                "measured": f"{self.out}/analysis/measured_comparison.csv",
                **self._figure_inputs(), **self.size_study_outputs}

    def _figure_inputs(self) -> dict[str, str]:
        return {FIGURE + name: path for name, path in self.figures.items()}

    def wildcard_constraints(self) -> dict[str, str]:
        return {
            "specimen": _alternatives(n for runs in self.specimen_info.values() for n in runs),
            "box_run": _alternatives(self.box_runs),
            "triaxial_run": _alternatives(self.liggghts_triaxial_runs),
            "size_test": "|".join(TESTS),
            "particles": r"\d+",
            "iteration": r"\d+",
            "engine": "|".join(ENGINES),
            "calibration_key": "[0-9a-f]{12}",
            "tool": _alternatives(self.tools),
            "condition": _alternatives(self.conditions),
            "bed": "fill|corrected",
            "soil": _alternatives(self.beds),
            "replicate": "|".join(self.seeds),
        }
