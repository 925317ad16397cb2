# Triaxial compression in YADE: isotropic consolidation at sigma3 by six walls, then
# strain-controlled axial loading along y. Rendered by dempipe.contexts.triaxial_context.
# Runs as `yade -n -x` under Debian's Python: imports only yade, numpy and the standard library.
import csv
import math

import numpy as np
from yade import pack

SEED = 1
PARTICLES = 150
RADIUS_MIN, RADIUS_MAX = 0.02344, 0.03907
SIGMA3 = 10000.0
STRAIN_RATE = 0.025
MAX_STRAIN = 0.04
DENSITY = 3080
RECORD_EVERY = 200

O.materials.append(FrictMat(young=31994880.81906895, poisson=0.001,
                            frictionAngle=math.atan(0.3), density=DENSITY, label="soil"))
O.materials.append(FrictMat(young=31994880.81906895, poisson=0.001, frictionAngle=0,
                            density=0, label="walls"))

# A loose cloud (about a quarter solid) in a cube sized for the requested particle count.
r_mean = 0.5 * (RADIUS_MIN + RADIUS_MAX)
mean_volume = 4.0 / 3.0 * math.pi * r_mean**3 * (1 + (RADIUS_MAX - RADIUS_MIN)**2 / (4 * r_mean**2))
side = (PARTICLES * mean_volume / 0.25) ** (1.0 / 3.0)
lower, upper = Vector3(0, 0, 0), Vector3(side, side, side)
walls = aabbWalls([lower, upper], thickness=0, material="walls")
wall_ids = O.bodies.append(walls)
cloud = pack.SpherePack()
cloud.makeCloud(lower, upper, rMean=r_mean, rRelFuzz=(RADIUS_MAX - RADIUS_MIN) / (2 * r_mean),
                num=PARTICLES, seed=SEED)
cloud.toSimulation(material="soil")
spheres = [b for b in O.bodies if isinstance(b.shape, Sphere)]

triax = TriaxialStressController(thickness=0, stressMask=7, internalCompaction=False,
                                 goal1=-SIGMA3, goal2=-SIGMA3, goal3=-SIGMA3, max_vel=1.0)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
        [Ip2_FrictMat_FrictMat_FrictPhys()],
        [Law2_ScGeom_FrictPhys_CundallStrack()],
    ),
    triax,
    NewtonIntegrator(damping=0.3),
]
O.dt = 0.5 * PWaveTimeStep()


def stresses():
    """Principal stresses, compression positive: sigma1 on the y walls, sigma3 the mean of x and z.

    triax.stress(i) is the stress on wall i, compression negative on every wall of a pair.
    """
    sx = -0.5 * (triax.stress(triax.wall_left_id)[0] + triax.stress(triax.wall_right_id)[0])
    sy = -0.5 * (triax.stress(triax.wall_bottom_id)[1] + triax.stress(triax.wall_top_id)[1])
    sz = -0.5 * (triax.stress(triax.wall_back_id)[2] + triax.stress(triax.wall_front_id)[2])
    return sy, 0.5 * (sx + sz)


# Consolidation: walls servo to sigma3 until the sample is in equilibrium at that stress.
while True:
    O.run(500, True)
    s1, s3 = stresses()
    if unbalancedForce() < 0.01 and abs(s1 - SIGMA3) < 0.01 * SIGMA3 and abs(s3 - SIGMA3) < 0.01 * SIGMA3:
        break
    if O.iter > 200000:
        raise RuntimeError("consolidation did not reach sigma3 within 200000 steps")
consolidation_steps = O.iter
porosity0 = triax.porosity
print("DEMPIPE consolidation_steps %d" % consolidation_steps)
print("DEMPIPE porosity_consolidated %.6g" % porosity0)

# Axial loading: strains count from the consolidated sample, not from the loose cloud.
triax.height0, triax.width0, triax.depth0 = triax.height, triax.width, triax.depth
triax.stressMask = 5
triax.goal2 = -STRAIN_RATE
triax.goal1 = triax.goal3 = -SIGMA3
mean_diameter = 2 * np.mean([b.shape.radius for b in spheres])
print("DEMPIPE inertial_number %.6g" % (STRAIN_RATE * mean_diameter * math.sqrt(DENSITY / SIGMA3)))

rows = []
volume0 = triax.height0 * triax.width0 * triax.depth0


def record():
    s1, s3 = stresses()
    strain = -triax.strain[1]
    volume = triax.height * triax.width * triax.depth
    rows.append((strain, s1, s3, s1 - s3, 1 - volume / volume0, triax.porosity, unbalancedForce()))
    print("DEMPIPE progress %.4f" % min(1.0, strain / MAX_STRAIN))
    if strain >= MAX_STRAIN:
        O.pause()


O.engines = O.engines + [PyRunner(iterPeriod=RECORD_EVERY, command="record()")]
start_iter = O.iter
O.run()
O.wait()

with open("curve.csv", "w", newline="") as fh:
    writer = csv.writer(fh)
    writer.writerow(["axial_strain", "sigma1_pa", "sigma3_pa", "deviator_pa", "volumetric_strain",
                     "porosity", "unbalanced_force"])
    writer.writerows(("%.8g" % v for v in row) for row in rows)

print("DEMPIPE particles %d" % len(spheres))
print("DEMPIPE steps %d" % O.iter)
print("DEMPIPE loading_steps %d" % (O.iter - start_iter))
print("DEMPIPE timestep_s %.6g" % O.dt)
print("DEMPIPE peak_sigma1_pa %.8g" % max(r[1] for r in rows))
print("DEMPIPE done")
