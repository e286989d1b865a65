# The Euler parameters of a rotation by phi about the unit axis u:
#   e0 = cos(phi/2), (e1, e2, e3) = u sin(phi/2).
# They are the unit quaternion with the scalar first: (e0, e1, e2, e3) = (w, x, y, z).
# A non-unit set is normalized (the caller is told) unless the node's strict
# parameter is true; all zeros, NaN or infinity is rejected.
# The default (all zero) is not a rotation: set e0 = 1.0 for the identity.

float64 e0   # scalar part, cos(phi/2)
float64 e1   # u_x sin(phi/2)
float64 e2   # u_y sin(phi/2)
float64 e3   # u_z sin(phi/2)
