# Three successive rotations about coordinate axes.
# Conventions (the README's "Conventions", word for word):
#   An Euler sequence is three letters from xyz, the axes of three successive rotations.
#   Lower case is extrinsic: each rotation is about the fixed (world) axes. Upper case
#   is intrinsic: each rotation is about the axes moved by the ones before. All 12
#   sequences are accepted in either case: 6 Tait-Bryan (xyz, xzy, yxz, yzx, zxy, zyx)
#   and 6 proper Euler (xyx, xzx, yxy, yzy, zxz, zyz). Angles are in sequence order. The
#   default xyz is ROS roll-pitch-yaw: xyz with (roll, pitch, yaw) is the same rotation
#   as intrinsic ZYX with (yaw, pitch, roll). Gimbal lock: when the middle angle is
#   within 1e-9 rad of +-pi/2 (Tait-Bryan) or of 0 or pi (proper Euler), only the sum or
#   difference of the other two is defined; the middle angle is then returned as exactly
#   its singular value, the third angle is 0 and gimbal_lock is true.
# sequence: an empty sequence means the node's euler_sequence parameter.
# angles: angles[0] is about the first letter's axis.

string sequence              # e.g. "xyz" (extrinsic) or "ZYX" (intrinsic); empty = node default
float64[3] angles            # (rad), in sequence order
