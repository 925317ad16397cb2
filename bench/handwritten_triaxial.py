# A plain, hand-written YADE triaxial test of the same physics as templates/yade/triaxial.py.j2:
# what a user would write without the toolkit (no progress markers, no bond bookkeeping, no
# output files). It starts from the same loose cloud (read from cloud.csv, which the benchmark
# writes with the toolkit's own generator), so both runs do the same work. The benchmark
# compares particle-steps per second.
# Usage: yade -j1 -n -x handwritten_triaxial.py params.json cloud.csv
import json
import math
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
O.bodies.append(aabbWalls([Vector3(0, 0, 0), Vector3(side, side, side)], thickness=0, material="walls"))
n = len(cloud)
for x, y, z, r in cloud:
    O.bodies.append(sphere((x, y, z), r, material="soil"))
s3 = p["sigma3"]
triax = TriaxialStressController(thickness=0, stressMask=7, internalCompaction=False,
                                 goal1=-s3, goal2=-s3, goal3=-s3, max_vel=1.0)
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
    sx = -0.5 * (triax.stress(triax.wall_left_id)[0] + triax.stress(triax.wall_right_id)[0])
    sy = -0.5 * (triax.stress(triax.wall_bottom_id)[1] + triax.stress(triax.wall_top_id)[1])
    sz = -0.5 * (triax.stress(triax.wall_back_id)[2] + triax.stress(triax.wall_front_id)[2])
    return sy, 0.5 * (sx + sz)


while True:
    O.run(500, True)
    s1, s3_now = stresses()
    if unbalancedForce() < 0.01 and abs(s1 - s3) < 0.01 * s3 and abs(s3_now - s3) < 0.01 * s3:
        break
consolidation = O.iter
setContactFriction(math.atan(p["friction"]))
cohesion.setCohesionNow = True
O.step()
triax.stressMask = 5
triax.goal2 = -p["strain_rate"]
h0 = triax.height
record = []


def step():
    record.append((1 - triax.height / h0, stresses()[0]))
    if record[-1][0] >= p["max_strain"]:
        O.pause()


O.engines = O.engines + [PyRunner(iterPeriod=p["record_every"], command="step()")]
O.run()
O.wait()
print("HANDWRITTEN particles %d steps %d consolidation %d" % (n, O.iter, consolidation))
