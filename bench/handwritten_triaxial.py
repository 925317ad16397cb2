# A plain, hand-written YADE triaxial test of the same physics as templates/yade/triaxial.py.j2:
# what a user would write without the toolkit (no progress markers, no bond bookkeeping, no
# output files), in the same boundary (a periodic cell or six walls, params["boundary"]). It
# starts from the same loose cloud (read from cloud.csv, which the benchmark writes with the
# toolkit's own generator), so both runs do the same work. The benchmark compares
# particle-steps per second.
# Usage: yade -j1 -n -x handwritten_triaxial.py params.json cloud.csv
import json
import math
import os
import sys

p = json.load(open(sys.argv[1]))
O.materials.append(CohFrictMat(young=p["young"], poisson=p["poisson"],
                               frictionAngle=math.atan(p["consolidation_friction"]),
                               density=p["density"], isCohesive=True,
                               normalCohesion=p["normal_cohesion"], shearCohesion=p["shear_cohesion"],
                               momentRotationLaw=True, etaRoll=p["rolling_resistance"],
                               alphaKr=p["rolling_stiffness"], label="soil"))
O.materials.append(CohFrictMat(young=p["young"], poisson=p["poisson"], frictionAngle=0, density=0,
                               isCohesive=False, label="walls"))
cloud = [[float(v) for v in line.split(",")] for line in open(sys.argv[2]).read().split()[1:]]
side = p["side"]
s3 = p["sigma3"]
periodic = p["boundary"] == "periodic"
if periodic:
    O.periodic = True
    O.cell.hSize = Matrix3(side, 0, 0, 0, side, 0, 0, 0, side)
    triax = PeriTriaxController(goal=(-s3, -s3, -s3), stressMask=7, dynCell=True,
                                maxStrainRate=(0.5, 0.5, 0.5), maxUnbalanced=0.01,
                                relStressTol=0.01, globUpdate=5, doneHook="pass")
    balanced = 0.05  # a servo-held cell never settles to the walls' 0.01
else:
    O.bodies.append(aabbWalls([Vector3(0, 0, 0), Vector3(side, side, side)], thickness=0,
                              material="walls"))
    triax = TriaxialStressController(thickness=0, stressMask=7, internalCompaction=False,
                                     goal1=-s3, goal2=-s3, goal3=-s3, max_vel=1.0)
    balanced = 0.01
n = len(cloud)
for x, y, z, r in cloud:
    O.bodies.append(sphere((x, y, z), r, material="soil"))
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom6D(), Ig2_Box_Sphere_ScGeom6D()],
                    [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(label="cohesion")],
                    [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True,
                                                                always_use_moment_law=True)]),
    triax,
    NewtonIntegrator(damping=p["local_damping"]),
]
O.dt = p["timestep_safety"] * PWaveTimeStep()


def stresses():
    if periodic:
        return -triax.stress[1], -0.5 * (triax.stress[0] + triax.stress[2])
    sx = -0.5 * (triax.stress(triax.wall_left_id)[0] + triax.stress(triax.wall_right_id)[0])
    sy = -0.5 * (triax.stress(triax.wall_bottom_id)[1] + triax.stress(triax.wall_top_id)[1])
    sz = -0.5 * (triax.stress(triax.wall_back_id)[2] + triax.stress(triax.wall_front_id)[2])
    return sy, 0.5 * (sx + sz)


def height():
    return O.cell.size[1] if periodic else triax.height


while True:
    O.run(500, True)
    s1, s3_now = stresses()
    if unbalancedForce() < balanced and abs(s1 - s3) < 0.01 * s3 and abs(s3_now - s3) < 0.01 * s3:
        break
consolidation = O.iter
setContactFriction(math.atan(p["friction"]))
cohesion.setCohesionNow = True
O.step()
rate, max_strain = p["strain_rate"], p["max_strain"]
triax.stressMask = 5
if periodic:
    triax.goal = (-s3, triax.strain[1] + math.log(1 - max_strain) - 0.1, -s3)
    triax.maxStrainRate = (10 * rate, rate, 10 * rate)
    triax.mass = 0.01 * triax.mass
else:
    triax.goal2 = -rate
h0 = height()
record = []


def step():
    record.append((1 - height() / h0, stresses()[0]))
    if record[-1][0] >= max_strain:
        O.pause()


O.engines = O.engines + [PyRunner(iterPeriod=p["record_every"], command="step()")]
O.run()
O.wait()
print("HANDWRITTEN particles %d steps %d consolidation %d scratch %s"
      % (n, O.iter, consolidation, os.path.dirname(O.tmpFilename())))
