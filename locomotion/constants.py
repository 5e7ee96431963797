"""Physical constants the training world and the deployed one share (a leaf: imports nothing of ours)."""

# the ground's contact friction: sliding, torsional (m), rolling (m); MuJoCo's default geom friction. The
# policy metadata records it, so sim2sim builds its ground alike.
GROUND_FRICTION = (1.0, 0.005, 0.0001)
