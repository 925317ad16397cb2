# Triaxial compression of a bonded sphere packing in YADE: isotropic consolidation at sigma3
# (by six walls or in a periodic cell: triaxial_walls.py.j2, triaxial_periodic.py.j2), cohesive
# bonds made once at every contact, then strain-controlled axial loading along y at constant
# sigma3 (axisymmetric, or in plane strain in the periodic cell). Rendered by
# calibration.triaxial.triaxial_context.
# Runs as `yade -n -x` under Debian's Python: imports only yade and the standard library.
import csv
import math
import random

SEED = 1
CLASS_RADII = [0.02344, 0.03907, ]
CLASS_COUNTS = [123, 27, ]
SIGMA3 = 10000.0
STRAIN_RATE = 0.025
MAX_STRAIN = 0.15
DENSITY = 3080
RECORD_EVERY = 200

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

# A loose cloud, a quarter solid, in a cube sized for the requested spheres.
solid = sum(n * 4.0 / 3.0 * math.pi * r**3 for r, n in zip(CLASS_RADII, CLASS_COUNTS))
side = (solid / 0.25) ** (1.0 / 3.0)
# Boundary of the triaxial specimen: a periodic cell, no walls, deformed by PeriTriaxController
# (the representative volume of the packing without the looser layer that walls leave).
# Loaded axisymmetrically (sigma3 on x and z) or in plane strain (sigma3 on x, no strain along
# z). Defines triax, CONSOLIDATED_UNBALANCED, stresses(), dimensions(), porosity() and
# start_loading() for triaxial.py.j2.
O.periodic = True
O.cell.hSize = Matrix3(side, 0, 0, 0, side, 0, 0, 0, side)


def servo_done():
    """PeriTriaxController pauses the run when its goal is met unless it has a hook; the
    loops of triaxial.py.j2 decide when a stage ends."""


triax = PeriTriaxController(goal=(-SIGMA3, -SIGMA3, -SIGMA3), stressMask=7, dynCell=True,
                            maxStrainRate=(0.5, 0.5, 0.5), maxUnbalanced=0.01,
                            relStressTol=0.01, globUpdate=5, doneHook="servo_done()")
# With no wall to rest on, a consolidated periodic packing under a servo-held cell keeps an
# unbalanced force of 0.02-0.05 (measured on 600 spheres); the walls' 0.01 is never reached.
CONSOLIDATED_UNBALANCED = 0.05


def stresses():
    """(sigma1, sigma2, sigma3), compression positive, from the cell's stress tensor
    (Love-Weber). Consolidation is isotropic in either loading."""
    s = triax.stress
    return -s[1], -0.5 * (s[0] + s[2]), -0.5 * (s[0] + s[2])


def dimensions():
    return tuple(O.cell.size)


def porosity():
    return 1 - solid / O.cell.volume


def start_loading():
    """Strain rate along y, sigma3 held on x and z.

    A strain-controlled axis of PeriTriaxController moves towards its goal (a logarithmic
    strain) at up to maxStrainRate: y's goal lies past the end of the test, so the rate holds.
    """
    triax.stressMask = 5
    triax.goal = (-SIGMA3, triax.strain[1] + math.log(1 - MAX_STRAIN) - 0.1, -SIGMA3)
    triax.maxStrainRate = (10 * STRAIN_RATE, STRAIN_RATE, 10 * STRAIN_RATE)
    # The cell's default mass (the spheres') lets sigma3 swing by 10 % when bonds break at
    # the peak; a hundredth of it holds sigma3 within about 1 % (measured: 150 spheres at
    # 10 kPa, the peak moved by 1 %).
    triax.mass = 0.01 * triax.mass


for centre, radius in loose_cloud((side, side, side), CLASS_RADII, CLASS_COUNTS, SEED):
    O.bodies.append(sphere(centre, radius, material="soil"))
spheres = [b for b in O.bodies if isinstance(b.shape, Sphere)]

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom6D(), Ig2_Box_Sphere_ScGeom6D()],
        [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=False,
                                                  setCohesionOnNewContacts=False,
                                                  label="cohesion")],
        [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True,
                                                    always_use_moment_law=True)],
    ),
    triax,
    NewtonIntegrator(damping=0.3),
]
O.dt = 0.5 * PWaveTimeStep()


def bonded_pairs():
    return [(i.id1, i.id2) for i in O.interactions
            if i.isReal and isinstance(i.phys, CohFrictPhys) and i.phys.cohesionBroken is False]


# Consolidation: the boundary servos to sigma3 until the sample is in equilibrium at it.
while True:
    O.run(500, True)
    s1, s2, s3 = stresses()
    if (unbalancedForce() < CONSOLIDATED_UNBALANCED and abs(s1 - SIGMA3) < 0.01 * SIGMA3
            and abs(s3 - SIGMA3) < 0.01 * SIGMA3):
        break
    if O.iter > 400000:
        raise RuntimeError("consolidation did not reach sigma3 in %d steps" % O.iter)
print("DEMPIPE consolidation_steps %d" % O.iter)
print("DEMPIPE porosity_consolidated %.6g" % porosity())

# The packing is made with consolidation_friction (a lower value makes it denser); the test
# itself runs with the calibrated friction, on existing contacts and new ones alike.
setContactFriction(math.atan(0.3))

# Bond every sphere-sphere contact once; later contacts stay frictional.
cohesion.setCohesionNow = True
O.step()
initial_bonds = bonded_pairs()
print("DEMPIPE bonds_initial %d" % len(initial_bonds))

# Axial loading along y. Strains are computed here from the specimen's dimensions, counted
# from the consolidated, bonded sample.
start_loading()
width0, height0, depth0 = dimensions()
volume0 = width0 * height0 * depth0
mean_diameter = 2 * sum(b.shape.radius for b in spheres) / len(spheres)
print("DEMPIPE inertial_number %.6g" % (STRAIN_RATE * mean_diameter * math.sqrt(DENSITY / SIGMA3)))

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


def record():
    s1, s2, s3 = stresses()
    width, height, depth = dimensions()
    strain = 1 - height / height0
    volumetric = 1 - width * height * depth / volume0
    rows.append((strain, s1, s2, s3, s1 - s3, volumetric, porosity(), len(bonded_pairs()),
                 unbalancedForce()))
    print("DEMPIPE progress %.4f %d" % (min(1.0, strain / MAX_STRAIN), O.iter))
    if past_peak(s1, SIGMA3) or strain >= MAX_STRAIN:
        O.pause()


O.engines = O.engines + [PyRunner(iterPeriod=RECORD_EVERY, command="record()")]
loading_start = O.iter
O.run()
O.wait()

with open("curve.csv", "w", newline="") as fh:
    writer = csv.writer(fh)
    writer.writerow(["axial_strain", "sigma1_pa", "sigma2_pa", "sigma3_pa", "deviator_pa",
                     "volumetric_strain", "porosity", "intact_bonds", "unbalanced_force"])
    writer.writerows(("%.8g" % v for v in row) for row in rows)

# The specimen after loading, for its picture: spheres, and every initial bond with its state.
intact = set(bonded_pairs())
with open("spheres.csv", "w", newline="") as fh:
    writer = csv.writer(fh)
    writer.writerow(["id", "x_m", "y_m", "z_m", "radius_m"])
    writer.writerows([b.id] + ["%.6g" % v for v in (*b.state.pos, b.shape.radius)] for b in spheres)
with open("bonds.csv", "w", newline="") as fh:
    writer = csv.writer(fh)
    writer.writerow(["id1", "id2", "intact"])
    writer.writerows((a, b, int((a, b) in intact)) for a, b in initial_bonds)

print("DEMPIPE particles %d" % len(spheres))
print("DEMPIPE steps %d" % O.iter)
print("DEMPIPE loading_steps %d" % (O.iter - loading_start))
print("DEMPIPE timestep_s %.6g" % O.dt)
print("DEMPIPE bonds_final %d" % len(intact))
print("DEMPIPE done")
