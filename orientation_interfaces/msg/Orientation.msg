# One rotation in every representation the node knows; all describe the same
# rotation.
# Conventions (the README's "Conventions", word for word):
#   Quaternions are Hamilton quaternions. ROS messages (geometry_msgs/Quaternion) order
#   a quaternion x, y, z, w; the library puts the scalar first, (w, x, y, z). A rotation
#   matrix in a message is float64[9] in row-major order (r00 r01 r02 r10 ... r22) and
#   acts on column vectors (p' = R p). A quaternion output is a unit quaternion with w
#   >= 0; at w = 0 exactly, the first non-zero of x, y, z is positive. An axis-angle
#   output has a unit axis and an angle in [0, pi]; the identity is angle 0 about the
#   axis (1, 0, 0).

geometry_msgs/Quaternion quaternion     # unit, x y z w order
EulerParameters euler_parameters        # e0 = quaternion.w, e1..e3 = x, y, z
AxisAngle axis_angle                    # unit axis, angle (rad) in [0, pi]
geometry_msgs/Vector3 rotation_vector   # axis * angle (rad)
float64[9] rotation_matrix              # row-major: r00 r01 r02 r10 ... r22; acts on column vectors
EulerAngles euler_angles                # sequence actually used (never empty), angles (rad)
bool gimbal_lock                        # true when euler_angles is at a singularity (third angle set to 0)
