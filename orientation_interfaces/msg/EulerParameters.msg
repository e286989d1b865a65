# The Euler parameters of a rotation.
# Conventions (the README's "Conventions", word for word):
#   ROS messages (geometry_msgs/Quaternion) order a quaternion x, y, z, w; the library
#   puts the scalar first, (w, x, y, z). The Euler parameters (e0, e1, e2, e3) of a
#   rotation by phi about the unit axis u are the same numbers, scalar first: e0 =
#   cos(phi/2), (e1, e2, e3) = u sin(phi/2).
# A non-unit set is normalized (the caller is told) unless the node's strict
# parameter is true; all zeros, NaN or infinity is rejected.
# The defaults (e0 = 1, the rest 0) are the identity, as in geometry_msgs/Quaternion
# (w = 1): a field left out of a message keeps its default.

float64 e0 1.0   # scalar part, cos(phi/2)
float64 e1 0.0   # u_x sin(phi/2)
float64 e2 0.0   # u_y sin(phi/2)
float64 e3 0.0   # u_z sin(phi/2)
