"""Load and validate a workflow config against ``config/schema.yaml``.

Validation is the only gate between a user's YAML and the engine inputs: what passes is plain
numbers, integers, lists of them and names from an enum, so nothing a user writes can become a
line of a LIGGGHTS deck or code in a YADE script.
"""

from __future__ import annotations

import copy
import functools
import itertools
import math
import re
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from dempipe.geometry import GeometryError, SweepGeometry
from dempipe.specimen_size import shear_box_rate
from dempipe.sweep import TOOL_PREFIX, label, with_values
from dempipe.virtual_tests import ENGINE_SPECIMENS, TESTS, calibration_test, size_study_tests

REPOSITORY = Path(__file__).resolve().parent.parent
SCHEMA_PATH = REPOSITORY / "config" / "schema.yaml"
NAME_PATTERN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$")


class ConfigError(ValueError):
    """A config that cannot be used; the message names every offending key."""


@functools.cache
def load_schema() -> dict:
    """The schema, read and checked once per process (treat it as read-only)."""
    with open(SCHEMA_PATH, encoding="utf-8") as fh:
        schema = yaml.safe_load(fh)
    jsonschema.Draft202012Validator.check_schema(schema)
    return schema


def read_yaml(path: str | Path) -> Any:
    try:
        with open(path, encoding="utf-8") as fh:
            return yaml.safe_load(fh)
    except FileNotFoundError:
        raise ConfigError(f"config file {path} does not exist") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"config file {path} is not valid YAML: {exc}") from None


def load_config(path: str | Path) -> dict:
    """Read ``path`` and return the validated config with defaults filled in."""
    config_name(path)
    return validate_config(read_yaml(path), source=str(path))


def config_name(path: str | Path) -> str:
    """The results folder name of a config: its file stem, checked to be a safe name."""
    stem = Path(path).stem
    if not NAME_PATTERN.match(stem):
        raise ConfigError(
            f"config file name {stem!r} cannot name a results folder: "
            "allowed are letters, digits, '_' and '-', starting with a letter or digit"
        )
    return stem


def validate_config(raw: Any, *, source: str = "config") -> dict:
    """Validate a parsed config; return a deep copy with schema defaults inserted."""
    schema = load_schema()
    if not isinstance(raw, dict):
        raise ConfigError(f"{source}: the top level must be a mapping of keys, got {_show(raw)}")
    problems = [_describe(err) for err in _schema_errors(schema, raw)]
    problems += _non_finite(raw)
    if not problems:
        config = _with_defaults(schema, copy.deepcopy(raw))
        problems = _cross_checks(config)
    if problems:
        listing = "\n  - ".join(problems)
        raise ConfigError(f"{source} is invalid:\n  - {listing}")
    return config


def _schema_errors(schema: dict, raw: dict) -> list[jsonschema.ValidationError]:
    validator = jsonschema.Draft202012Validator(schema)
    return sorted(validator.iter_errors(raw), key=lambda e: [str(p) for p in e.absolute_path])


def _key(path) -> str:
    parts = [f"[{p}]" if isinstance(p, int) else f".{p}" for p in path]
    return "".join(parts).lstrip(".") or "(top level)"


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _allowed(schema: dict) -> str:
    """A short human description of what a schema node accepts."""
    if "enum" in schema:
        return "one of " + ", ".join(map(repr, schema["enum"]))
    kind = schema.get("type", "value")
    if kind == "object":
        keys = ", ".join(sorted(schema.get("properties", {})))
        return f"a mapping with keys {keys}"
    if kind == "array":
        item = _allowed(schema.get("items", {}))
        distinct = " distinct" if schema.get("uniqueItems") else ""
        return (f"a list of {schema.get('minItems', 0)} to {schema.get('maxItems', 'any')}"
                f"{distinct} items, each {item}")
    low = schema.get("minimum", schema.get("exclusiveMinimum"))
    high = schema.get("maximum", schema.get("exclusiveMaximum"))
    left = "(" if "exclusiveMinimum" in schema else "["
    right = ")" if "exclusiveMaximum" in schema else "]"
    bounds = f" in {left}{low}, {high}{right}" if low is not None or high is not None else ""
    return f"{'an' if kind == 'integer' else 'a'} {kind}{bounds}"


def _describe(err: jsonschema.ValidationError) -> str:
    path = list(err.absolute_path)
    if err.validator == "additionalProperties":
        extra = sorted(set(err.instance) - set(err.schema.get("properties", {})))
        where = _key(path)
        return (f"{where}: unknown key(s) {', '.join(map(repr, extra))}; "
                f"allowed keys: {', '.join(sorted(err.schema.get('properties', {})))}")
    if err.validator == "required":
        missing = err.message.split("'")[1]
        return f"{_key(path + [missing])}: required key is missing"
    hint = ""
    if isinstance(err.instance, str) and _looks_numeric(err.instance):
        hint = " (YAML reads a number such as 1e6 without a dot as text: write 1.0e+6)"
    return (f"{_key(path)}: value {_show(err.instance)} is not allowed; "
            f"allowed: {_allowed(err.schema)}{hint}")


def _looks_numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _non_finite(node: Any, path: tuple = ()) -> list[str]:
    """JSON-schema bounds do not reject NaN (every comparison is false), so check it here."""
    if isinstance(node, dict):
        return [p for k, v in node.items() for p in _non_finite(v, path + (k,))]
    if isinstance(node, list):
        return [p for i, v in enumerate(node) for p in _non_finite(v, path + (i,))]
    if isinstance(node, float) and not math.isfinite(node):
        return [f"{_key(path)}: value {node!r} is not allowed; allowed: a finite number"]
    return []


def _with_defaults(schema: dict, node: dict) -> dict:
    for key, sub in schema.get("properties", {}).items():
        if key not in node and "default" in sub:
            node[key] = copy.deepcopy(sub["default"])
        if isinstance(node.get(key), dict):
            _with_defaults(sub, node[key])
    return node


def _cross_checks(config: dict) -> list[str]:
    """Rules that involve more than one key."""
    problems = []
    p, b, t = config["particles"], config["bin"], config["triaxial"]
    if p["radius_max_m"] < p["radius_min_m"]:
        problems.append(f"particles.radius_max_m: value {p['radius_max_m']} is below "
                        f"particles.radius_min_m = {p['radius_min_m']}; allowed: >= radius_min_m")
    if b["soil_depth_m"] > b["height_m"]:
        problems.append(f"bin.soil_depth_m: value {b['soil_depth_m']} exceeds bin.height_m = "
                        f"{b['height_m']}; allowed: <= height_m")
    diameter = 2 * p["radius_max_m"]
    for key in ("length_m", "width_m", "soil_depth_m"):
        if b[key] < 4 * diameter:
            problems.append(f"bin.{key}: value {b[key]} is under four of the largest particle "
                            f"diameters ({4 * diameter:.4g} m); allowed: >= {4 * diameter:.4g}")
    if t["loading"] == "plane_strain" and t["boundary"] != "periodic":
        problems.append(f"triaxial.loading: value 'plane_strain' needs triaxial.boundary "
                        f"'periodic', not {t['boundary']!r}; allowed with {t['boundary']!r}: "
                        "'axisymmetric'")
    for key, values in (("triaxial.confining_pressures_pa", t["confining_pressures_pa"]),
                        ("shear_box.normal_stresses_pa", config["shear_box"]["normal_stresses_pa"])):
        if any(b_ <= a for a, b_ in zip(values, values[1:])):
            problems.append(f"{key}: value {values} is not allowed; allowed: strictly increasing values")
    for engine, key in ENGINE_SPECIMENS.items():
        counts = config["calibration"].get(key)
        _, section, stresses_key, _ = TESTS[calibration_test(config, engine)]
        stresses = config[section][stresses_key]
        if counts is not None and len(counts) != len(stresses):
            problems.append(f"calibration.{key}: value {counts} has {len(counts)} counts for "
                            f"{len(stresses)} {section}.{stresses_key}; allowed: one count "
                            "per stress")
    problems += _calibration_checks(config["calibration"], config["contact"])
    problems += _phi_parameter_checks(config["liggghts_soil"])
    problems += _compaction_lever_checks(config["liggghts_soil"])
    problems += _liggghts_soil_checks(config["contact"])
    for key, path in config.get("measurements", {}).items():
        if not (REPOSITORY / path).is_file():
            problems.append(f"measurements.{key}: value {path!r} is not a file in the "
                            f"repository ({REPOSITORY}); allowed: an existing CSV file")
    cad = config["tool"].get("cad")
    if cad is not None and not (REPOSITORY / cad["file"]).is_file():
        problems.append(f"tool.cad.file: value {cad['file']!r} is not a file in the repository "
                        f"({REPOSITORY}); allowed: an existing STL, STEP or other mesh file")
    problems += _tool_checks(config["tool"], config["study"], b)
    problems += _sweep_checks(config)
    study = config.get("size_study", {})
    factors = study.get("particle_factors")
    if factors is not None and not ({1, 2} <= set(factors) and factors == sorted(set(factors))):
        problems.append(f"size_study.particle_factors: value {factors} is not allowed; allowed: "
                        "strictly increasing factors that include 1 and 2")
    liggghts_test = calibration_test(config, "liggghts")
    for test in study.get("tests", ()):
        if TESTS[test][0] == "liggghts" and test != liggghts_test:
            problems.append(f"size_study.tests: value {test!r} is not the LIGGGHTS calibration's "
                            f"test (liggghts_soil.calibration_test = "
                            f"{config['liggghts_soil']['calibration_test']!r}), whose iteration 0 "
                            f"the size study extends; allowed: yade_triaxial, yade_shear_box, "
                            f"{liggghts_test}")
    # a box smaller than the config's is run only by a size study of a shear-box test
    studies_a_box = any(TESTS[test][1] == "shear_box" for test in size_study_tests(config))
    box_factors = factors if studies_a_box else None
    problems += _quasi_static_checks(p, t, config["shear_box"], min([1, *(box_factors or [])]))
    return problems


def quasi_static(particles: dict, triaxial: dict, shear_box: dict, factor: float = 1.0) -> dict:
    """Each virtual test's inertial number at its lowest stress, with its rate and its limit:
    the triaxial's at its axial strain rate, the box's at its frame speed over the specimen's
    height (in the box of ``factor`` times the config's spheres); and whether the higher
    stresses load at that inertial number too (``equal_inertial_number``) or at the same rate,
    so at a lower one (``constant``)."""
    diameter = particles["radius_min_m"] + particles["radius_max_m"]
    box = {**shear_box, "specimen_particles": round(factor * shear_box["specimen_particles"])}
    tests = {"triaxial": (triaxial, triaxial["strain_rate_1_s"],
                          triaxial["confining_pressures_pa"], triaxial["rate_with_pressure"]),
             "shear_box": (shear_box, shear_box_rate(particles, box),
                           shear_box["normal_stresses_pa"], shear_box["speed_with_stress"])}
    return {name: {"rate_1_s": rate, "at_stress_pa": min(stresses),
                   "inertial_number": inertial_number(rate, diameter, particles["density_kg_m3"],
                                                      min(stresses)),
                   "max_inertial_number": section["max_inertial_number"],
                   "rate_with_stress": with_stress}
            for name, (section, rate, stresses, with_stress) in tests.items()}


def _quasi_static_checks(particles: dict, triaxial: dict, shear_box: dict,
                         smallest_factor: float) -> list[str]:
    """``quasi_static`` against the limits, the box in the smallest one the config runs (the
    size study's, when it has one)."""
    box_where = "normal stress" + (
        f" in the size study's box of {round(smallest_factor * shear_box['specimen_particles'])} "
        "spheres" if smallest_factor < 1 else "")
    words = {"triaxial": ("strain_rate_1_s", "confining pressure", "a rate", "1/s"),
             "shear_box": ("shear_velocity_m_s", box_where, "a speed", "m/s")}
    sections = {"triaxial": triaxial, "shear_box": shear_box}
    problems = []
    for name, test in quasi_static(particles, triaxial, shear_box, smallest_factor).items():
        key, stress_name, allowed, unit = words[name]
        value, inertial = sections[name][key], test["inertial_number"]
        limit = test["max_inertial_number"]
        if inertial > limit:
            problems.append(
                f"{name}.{key}: value {value} gives inertial number {inertial:.3g} at the "
                f"lowest {stress_name}, above {name}.max_inertial_number = {limit}; allowed: "
                f"{allowed} up to {value * limit / inertial:.3g} {unit}")
    return problems


def _phi_parameter_checks(soil: dict) -> list[str]:
    """The coefficient the LIGGGHTS loop steps for phi is given and starts inside its bounds."""
    name = soil["calibrate_phi_with"]
    if name not in soil:
        return [f"liggghts_soil.{name}: missing; liggghts_soil.calibrate_phi_with is {name!r}, "
                f"so the loop starts from it; allowed: a value in liggghts_soil.{name}_min/max "
                f"= [{soil[name + '_min']}, {soil[name + '_max']}]"]
    return _outside_bounds(f"liggghts_soil.{name}", soil[name], f"liggghts_soil.{name}",
                           soil[f"{name}_min"], soil[f"{name}_max"])


def _compaction_lever_checks(soil: dict) -> list[str]:
    """A loop that scales the compaction stress keeps it inside the stress's own bounds."""
    if soil["calibrate_c_with"] != "compaction_stress_pa":
        return []
    bounds = load_schema()["properties"]["liggghts_soil"]["properties"]["compaction_stress_pa"]
    stress, low, high = soil["compaction_stress_pa"], bounds["minimum"], bounds["maximum"]
    lowest, highest = stress * soil["cohesion_scale_min"], stress * soil["cohesion_scale_max"]
    why = (f"(liggghts_soil.calibrate_c_with is 'compaction_stress_pa', compaction_stress_pa "
           f"= {stress}, and the stress's bounds are [{low:g}, {high:g}] Pa)")
    problems = []
    if lowest < low:
        problems.append(f"liggghts_soil.cohesion_scale_min: value {soil['cohesion_scale_min']} "
                        f"would press at {lowest:.6g} Pa {why}; allowed: >= {low / stress:.6g}")
    if highest > high:
        problems.append(f"liggghts_soil.cohesion_scale_max: value {soil['cohesion_scale_max']} "
                        f"would press at {highest:.6g} Pa {why}; allowed: <= {high / stress:.6g}")
    return problems


def _outside_bounds(key: str, value: float, bounds: str, low: float, high: float) -> list[str]:
    """The problem of a loop's starting value outside its search bounds ``bounds``_min/max."""
    if low <= value <= high:
        return []
    return [f"{key}: value {value} lies outside {bounds}_min/max = [{low}, {high}]; "
            "allowed: inside them"]


def _liggghts_soil_checks(contact_cfg: dict) -> list[str]:
    """What hooke/hysteresis needs of the contact section: it unloads at Kn and loads at Ks,
    so Kn > Ks (LIGGGHTS divides by k2max - k1), and its dashpot, set from the damping ratio
    of Kn, is sqrt(Kn / Ks) times that ratio of Ks, which must stay under critical."""
    kn, ks = contact_cfg["normal_stiffness_n_m"], contact_cfg["shear_stiffness_n_m"]
    if ks >= kn:
        return [f"contact.shear_stiffness_n_m: value {ks} is not below contact.normal_stiffness_n_m"
                f" = {kn}; allowed: < normal_stiffness_n_m (the LIGGGHTS soil loads at Ks and "
                "unloads at Kn)"]
    zeta = contact_cfg["viscous_damping_normal"]
    if zeta * (kn / ks) ** 0.5 >= 1.0:
        return [f"contact.viscous_damping_normal: value {zeta} is overdamped for the LIGGGHTS "
                f"soil (Kn/Ks = {kn / ks:.4g}); allowed: < {(ks / kn) ** 0.5:.4g}"]
    return []


def _calibration_checks(calibration: dict, contact_cfg: dict) -> list[str]:
    problems = []
    given = sorted(calibration["target"])
    if len(given) != 1:
        problems.append(f"calibration.target: keys {given} given; allowed: exactly one of "
                        "lab_triaxial, soil_type, strength")
    lab = calibration["target"].get("lab_triaxial")
    if lab and len(lab["sigma3_pa"]) != len(lab["sigma1_pa"]):
        problems.append(f"calibration.target.lab_triaxial: {len(lab['sigma3_pa'])} sigma3_pa but "
                        f"{len(lab['sigma1_pa'])} sigma1_pa values; allowed: one sigma1 per sigma3")
    elif lab and any(s1 <= s3 for s3, s1 in zip(lab["sigma3_pa"], lab["sigma1_pa"])):
        problems.append("calibration.target.lab_triaxial.sigma1_pa: value "
                        f"{lab['sigma1_pa']} is not allowed; allowed: each above its sigma3")
    start = calibration.get("start")
    friction_key, friction = (("calibration.start.friction", start["friction"]) if start
                              else ("contact.friction", contact_cfg["friction"]))
    problems += _outside_bounds(friction_key, friction, "calibration.friction",
                                calibration["friction_min"], calibration["friction_max"])
    if start:
        problems += _outside_bounds("calibration.start.strength_scale", start["strength_scale"],
                                    "calibration.bond_strength_scale",
                                    calibration["bond_strength_scale_min"],
                                    calibration["bond_strength_scale_max"])
    return problems


def _tool_checks(tool: dict, study: dict, bin_cfg: dict) -> list[str]:
    problems = []
    geometry = tool["geometry"]
    try:
        SweepGeometry(**geometry).check()
    except GeometryError as exc:
        problems.append(f"tool.geometry.{exc}")
    if geometry["wing_span_m"] >= bin_cfg["width_m"]:
        problems.append(f"tool.geometry.wing_span_m: value {geometry['wing_span_m']} is not less "
                        f"than bin.width_m = {bin_cfg['width_m']}; allowed: a tool narrower than the bin")
    # one swept key's values are checked on their own (_sweep_checks); several together here
    swept = {label(path): values for path, values in study.get("sweep", {}).items()
             if path.startswith(TOOL_PREFIX)}
    if len(swept) < 2:
        swept = {}
    for rake in study_values(study, "rake_deg"):
        for values in itertools.product(*swept.values()):
            variant = dict(zip(swept, values))
            try:
                SweepGeometry(**{**geometry, **variant, "rake_deg": rake}).check()
            except GeometryError as exc:
                where = "".join(f", {k} {v}" for k, v in variant.items())
                problems.append(f"study.rake_deg: value {rake}{where} makes no sweep ({exc})")
    deepest = max(study_values(study, "depth_m"))
    if deepest >= bin_cfg["soil_depth_m"]:
        problems.append(f"study.depth_m: value {deepest} is not less than bin.soil_depth_m = "
                        f"{bin_cfg['soil_depth_m']}; allowed: depths inside the soil")
    if "cad" not in tool and geometry["shank_height_m"] <= deepest:
        problems.append(f"tool.geometry.shank_height_m: value {geometry['shank_height_m']} does not "
                        f"rise above the deepest working depth {deepest}; allowed: > {deepest}")
    return problems


def _sweep_checks(config: dict) -> list[str]:
    """Each swept value must be one its key accepts: the config with it in place is checked
    whole, against the schema and the rules above."""
    problems = []
    sweep = config["study"].get("sweep", {})
    if "cad" in config["tool"]:
        problems += [f"study.sweep.{path}: a CAD tool has no parametric geometry to sweep; "
                     "allowed: tool-geometry sweeps with the parametric sweep only"
                     for path in sweep if path.startswith(TOOL_PREFIX)]
    for path, values in sweep.items():
        for i, value in enumerate(values):
            trial = with_values(config, {path: value})
            del trial["study"]["sweep"]
            found = [_describe(e) for e in _schema_errors(load_schema(), trial)] or _cross_checks(trial)
            problems += [f"study.sweep.{path}[{i}] = {value!r}: {problem}" for problem in found]
    return problems


def study_values(study: dict, key: str) -> list:
    """Every value of ``key`` the passes use: the grid's and the validation condition's."""
    values = list(study[key])
    if "validation" in study:
        values.append(study["validation"][key])
    return sorted(set(values))


def inertial_number(strain_rate: float, diameter: float, density: float, pressure: float) -> float:
    """I = rate * d * sqrt(rho / p): below about 1e-3 a granular test is quasi-static."""
    return strain_rate * diameter * math.sqrt(density / pressure)
