# A rotation by an angle about an axis.
# The axis need not be unit length; it is normalized before use. A zero,
# NaN or infinite axis is rejected.
# Conventions (the README's "Conventions", word for word):
#   Angles are in radians and frames are right-handed (REP-103). A positive angle turns
#   counter-clockwise seen from the tip of the axis. An axis-angle output has a unit
#   axis and an angle in [0, pi]; the identity is angle 0 about the axis (1, 0, 0).

geometry_msgs/Vector3 axis   # rotation axis, any non-zero finite length
float64 angle                # rotation angle (rad)
