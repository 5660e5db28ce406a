# A lounge of curved furniture (scripts/make_lounge.py), as a published environment package
# comes: 101 links of bent-tube chairs, sofas, plants, round tables and lamps, 540k triangles
# drawn, with a collision box per piece of furniture. The robot crosses the open floor in the
# middle, between four tables ringed by chairs.
name: lounge
robot: ../resources/robots/hrp2c/hrp2c.yaml
environment:
  - name: lounge
    urdf: lounge/lounge.urdf
start: { base: [3.6, 4.5, 0.0] }
goal: { base: [5.6, 4.5, 0.0] }
planner: { seed: 1, clearance: 0.005, timeout: 30, bounds: [3.2, 3.4, 6.0, 5.6] }
