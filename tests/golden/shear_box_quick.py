# Direct shear box in YADE: a square box of facets split at the shear plane, a lid held at a
# constant normal force, cohesive bonds made once after consolidation, then the upper frame
# pulled along x at constant speed. Rendered by calibration.shear_box.shear_box_context.
# Runs as `yade -n -x` under Debian's Python: imports only yade and the standard library.
# Gravity is off, as in the triaxial test: the applied stresses set the state.
import csv
import math
import random

SEED = 1
CLASS_RADII = [0.02344, 0.03907, ]
CLASS_COUNTS = [247, 53, ]
NORMAL_STRESS = 10000.0
VELOCITY = 0.02
MAX_DISPLACEMENT_FRACTION = 0.1
DENSITY = 3080
RECORD_EVERY = 200
SERVO_EVERY = 10

# Soil spheres: CohFrictMat, consolidated with consolidation_friction (the test's own friction
# is set after consolidation); bonds (CohFrictPhys) are made only on command. Walls never bond.
O.materials.append(CohFrictMat(
    young=31994880.81906895, poisson=0.25, frictionAngle=math.atan(0.1),
    density=DENSITY, isCohesive=True, normalCohesion=314159.2653589793,
    shearCohesion=3141.592653589793, momentRotationLaw=True, etaRoll=0.3,
    alphaKr=2.0, fragile=True, label="soil"))
O.materials.append(CohFrictMat(
    young=31994880.81906895, poisson=0.25, frictionAngle=0, density=0, isCohesive=False,
    momentRotationLaw=False, label="walls"))

def loose_cloud(size, radii, counts, seed):
    """Random non-overlapping spheres in the box [0, size]: counts[i] of radius radii[i].

    Random sequential addition, largest first, with a hash grid of cells one largest diameter
    wide, so each new sphere is checked only against its neighbours.
    """
    rng = random.Random(seed)
    cell = 2 * max(radii)
    grid, placed = {}, []
    for radius, count in sorted(zip(radii, counts), reverse=True):
        for _ in range(count):
            for _attempt in range(100000):
                c = [rng.uniform(radius, s - radius) for s in size]
                key = tuple(int(x // cell) for x in c)
                near = (placed[j] for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)
                        for j in grid.get((key[0] + dx, key[1] + dy, key[2] + dz), ()))
                if all(sum((a - b) ** 2 for a, b in zip(c, p)) >= (radius + r) ** 2 for p, r in near):
                    break
            else:
                raise RuntimeError("no room for another sphere of radius %g" % radius)
            grid.setdefault(key, []).append(len(placed))
            placed.append((c, radius))
    return [(Vector3(*c), r) for c, r in placed]

# The box of dempipe.specimen_size.shear_box_geometry, shared with the LIGGGHTS shear box.
side = 0.42420569977783024
plane = 0.12726170993334907
cloud_height = 0.5904943340907395
lower = O.bodies.append(geom.facetBox((side / 2, side / 2, plane / 2), (side / 2, side / 2, plane / 2),
                                      wallMask=31, material="walls"))
upper = O.bodies.append(geom.facetBox((side / 2, side / 2, plane + cloud_height / 2),
                                      (side / 2, side / 2, cloud_height / 2), wallMask=15,
                                      material="walls"))
lid = O.bodies.append(box((side / 2, side / 2, cloud_height + 0.01 * side),
                          (0.75 * side, 0.75 * side, 0.01 * side), fixed=True, material="walls"))
for centre, radius in loose_cloud((side, side, cloud_height), CLASS_RADII, CLASS_COUNTS, SEED):
    O.bodies.append(sphere(centre, radius, material="soil"))
spheres = [b for b in O.bodies if isinstance(b.shape, Sphere)]
lid_body = O.bodies[lid]
target_force = NORMAL_STRESS * side**2

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom6D(), Ig2_Facet_Sphere_ScGeom6D(), Ig2_Box_Sphere_ScGeom6D()],
        [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=False,
                                                  setCohesionOnNewContacts=False,
                                                  label="cohesion")],
        [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True,
                                                    always_use_moment_law=True)],
    ),
    PyRunner(iterPeriod=SERVO_EVERY, command="servo()"),
    NewtonIntegrator(damping=0.3, gravity=(0, 0, 0)),
]
O.dt = 0.5 * PWaveTimeStep()

# Proportional-integral servo on the lid's speed. The force on the lid changes by about
# stiffness * speed * interval per call; the proportional gain would close half the error
# each call on a bed as stiff as one contact per particle under the lid, and the integral
# removes the lag while the specimen dilates during shear.
# (ServoPIDController's `current` did not follow the lid force in YADE 2023.02a tests.)
bed_stiffness = 1000000.0 * (side / (2 * max(CLASS_RADII))) ** 2
interval = SERVO_EVERY * O.dt
gain = 0.5 / (bed_stiffness * interval)
integral_time = 20 * interval
max_speed = 0.05 * side / (1000 * O.dt)
servo_state = {"integral": 0.0}


def lid_force():
    return O.forces.f(lid)[2]


def servo():
    error = target_force - lid_force()
    servo_state["integral"] += error * interval
    speed = gain * (error + servo_state["integral"] / integral_time)
    lid_body.state.vel = Vector3(0, 0, -max(-max_speed, min(max_speed, speed)))


def bonded_pairs():
    return [(i.id1, i.id2) for i in O.interactions
            if i.isReal and isinstance(i.phys, CohFrictPhys) and i.phys.cohesionBroken is False]


# Consolidation under the lid's normal force.
while True:
    O.run(500, True)
    if unbalancedForce() < 0.01 and abs(lid_force() - target_force) < 0.02 * target_force:
        break
    if O.iter > 400000:
        raise RuntimeError("consolidation did not reach the normal stress in %d steps" % O.iter)
height = lid_body.state.pos[2] - lid_body.shape.extents[2]
print("DEMPIPE consolidation_steps %d" % O.iter)
print("DEMPIPE specimen_height_m %.6g" % height)
print("DEMPIPE shear_plane_height_m %.6g" % plane)
if height < 1.5 * plane:
    raise RuntimeError("the consolidated specimen (%.4g m) barely reaches above the shear plane "
                       "(%.4g m)" % (height, plane))

setContactFriction(math.atan(0.3))
cohesion.setCohesionNow = True
O.step()
print("DEMPIPE bonds_initial %d" % len(bonded_pairs()))

# Shear: the upper frame moves along +x; the lid keeps pressing.
O.engines = O.engines + [TranslationEngine(ids=list(upper), translationAxis=(1, 0, 0),
                                           velocity=VELOCITY)]
start_time, lid0 = O.time, lid_body.state.pos[2]
max_displacement = MAX_DISPLACEMENT_FRACTION * side
rows = []
# Loading ends past the peak once the stress read at a record has fallen STOP_DROP below its
# peak so far (None: never), a peak above the floor the test gives: where loading starts, 0.8
# of the peak so far is no fall (sigma1 starts at sigma3; a box's first tau can be negative).
STOP_DROP = 0.2
peak = {"stress": -math.inf}


def past_peak(stress, floor):
    peak["stress"] = max(peak["stress"], stress)
    return (STOP_DROP is not None and peak["stress"] > floor
            and stress <= (1 - STOP_DROP) * peak["stress"])


def far_side_x(frame, below):
    """x-force on a frame's facets from the spheres centred across the shear plane from it
    (below it for the upper frame), which only the frame's edge at the plane can touch. A
    contact's force acts on id2, its opposite on id1."""
    total = 0.0
    for facet in frame:
        for i in O.interactions.withBody(facet):
            sphere = i.id2 if i.id1 == facet else i.id1
            if i.isReal and (O.bodies[sphere].state.pos[2] < plane) == below:
                force = i.phys.normalForce + i.phys.shearForce
                total += force[0] if i.id2 == facet else -force[0]
    return total


def record():
    displacement = VELOCITY * (O.time - start_time)
    area = side * (side - displacement)
    upper_x = sum(O.forces.f(i)[0] for i in upper)
    lower_x = sum(O.forces.f(i)[0] for i in lower)
    # particles push the upper frame back (-x) and the lower frame forward (+x)
    tau = 0.5 * (lower_x - upper_x) / area
    # The part of tau the frames' edges carry: with each half in equilibrium, tau is the
    # spheres' own shear across the plane plus this.
    edge_tau = (far_side_x(lower, False) - far_side_x(upper, True)) / area
    travel = displacement / max_displacement
    rows.append((displacement, tau, lid_force() / area, lid_body.state.pos[2] - lid0,
                 len(bonded_pairs()), edge_tau, travel))
    print("DEMPIPE progress %.4f %d" % (min(1.0, travel), O.iter))
    # the floor a tenth of the normal stress, which any soil's strength exceeds
    if past_peak(tau, 0.1 * NORMAL_STRESS) or displacement >= max_displacement:
        O.pause()


O.engines = O.engines[:-2] + [PyRunner(iterPeriod=RECORD_EVERY, command="record()")] + O.engines[-2:]
shear_start = O.iter
O.run()
O.wait()

with open("shear.csv", "w", newline="") as fh:
    writer = csv.writer(fh)
    writer.writerow(["shear_displacement_m", "tau_pa", "normal_stress_pa", "normal_displacement_m",
                     "intact_bonds", "edge_tau_pa", "travel_fraction"])
    writer.writerows(("%.8g" % v for v in row) for row in rows)

print("DEMPIPE particles %d" % len(spheres))
print("DEMPIPE steps %d" % O.iter)
print("DEMPIPE shear_steps %d" % (O.iter - shear_start))
print("DEMPIPE box_side_m %.6g" % side)
print("DEMPIPE timestep_s %.6g" % O.dt)
print("DEMPIPE done")
