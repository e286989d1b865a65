"""
Offline converter: one rotation in, every representation out; no ROS needed.

    python -m orientation_node.convert --axis-angle 1 1 1 2.0943951
    orientation-convert --euler ZYX 90 0 0 --degrees --json
    orientation-convert --matrix 0 -1 0 1 0 0 0 0 1 --sequence zxz

Inputs (exactly one): ``--axis-angle X Y Z ANGLE``, ``--quaternion X Y Z W``
(geometry_msgs order), ``--euler-parameters E0 E1 E2 E3`` (scalar first),
``--euler SEQ A B C``, ``--matrix`` nine values row-major, ``--rotation-vector X Y Z``.
``--degrees`` reads and prints angles in degrees; ``--sequence`` picks the Euler
sequence of the output (default ``xyz``); ``--json`` prints JSON. A bad input is
one line on stderr and exit code 1 (2 for a malformed command line).
"""

import argparse
import json
import math
import sys

from orientation_node import conversions as conv
from orientation_node import rotation as rot

PROG = 'orientation-convert'


def _parser():
    parser = argparse.ArgumentParser(
        prog=PROG, description='Convert a rotation to every representation '
        '(radians unless --degrees; quaternions printed x y z w).')
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument('--axis-angle', nargs=4, type=float, metavar=('X', 'Y', 'Z', 'ANGLE'))
    group.add_argument('--quaternion', nargs=4, type=float, metavar=('X', 'Y', 'Z', 'W'))
    group.add_argument('--euler-parameters', nargs=4, type=float,
                       metavar=('E0', 'E1', 'E2', 'E3'))
    group.add_argument('--euler', nargs=4, metavar=('SEQ', 'A', 'B', 'C'))
    group.add_argument('--matrix', nargs=9, type=float, metavar='M')
    group.add_argument('--rotation-vector', nargs=3, type=float, metavar=('X', 'Y', 'Z'))
    parser.add_argument('--degrees', action='store_true', help='angles in and out in degrees')
    parser.add_argument('--sequence', default='xyz', help='Euler sequence of the output')
    parser.add_argument('--json', action='store_true', help='print JSON')
    return parser


def _labelled(function, q, field, layout):
    """Return ``function(q)``; its error quotes ``q`` in the order the user typed it."""
    try:
        return function(q)
    except rot.RotationError as error:
        raise rot.RotationError(field, error.detail_in(layout)) from None


def _input_quaternion(args):
    """Return the canonical unit quaternion (w, x, y, z) of the chosen input."""
    scale = math.pi / 180.0 if args.degrees else 1.0
    if args.axis_angle:
        x, y, z, angle = args.axis_angle
        return rot.axis_angle_to_quaternion((x, y, z), angle * scale)
    if args.quaternion:
        q = conv.quaternion_from_xyzw(args.quaternion)
        return rot.canonical(_labelled(rot.normalize, q, 'quaternion', conv.XYZW))
    if args.euler_parameters:
        return rot.canonical(_labelled(rot.normalize, args.euler_parameters,
                                       'euler_parameters', conv.EULER_PARAMETERS))
    if args.euler:
        sequence, *values = args.euler
        try:
            angles = [float(v) * scale for v in values]
        except ValueError:
            raise rot.RotationError('angles', f'{values} are not numbers') from None
        return rot.euler_to_quaternion(angles, sequence)
    if args.matrix:
        m = args.matrix
        return rot.matrix_to_quaternion((m[0:3], m[3:6], m[6:9]))
    return rot.rotation_vector_to_quaternion([v * scale for v in args.rotation_vector])


def representations(q, sequence, degrees=False):
    """Return a dict of every representation of the rotation ``q`` (rot.representations)."""
    unit = 180.0 / math.pi if degrees else 1.0
    r = rot.representations(q, sequence)
    return {
        'quaternion_xyzw': conv.quaternion_to_xyzw(r.quaternion),
        'euler_parameters': list(r.quaternion),
        'axis_angle': {'axis': list(r.axis), 'angle': r.angle * unit},
        'rotation_vector': [c * unit for c in r.rotation_vector],
        'rotation_matrix': [list(row) for row in r.matrix],
        'euler_angles': {'sequence': r.sequence, 'angles': [a * unit for a in r.euler_angles]},
        'gimbal_lock': r.gimbal_lock,
        'angle_unit': 'deg' if degrees else 'rad',
    }


def _text(rep):
    f = '{:.9g}'.format
    aa = rep['axis_angle']
    ea = rep['euler_angles']
    u = rep['angle_unit']
    rows = '\n'.join('                   [' + ', '.join(f(v) for v in row) + ']'
                     for row in rep['rotation_matrix'])
    lines = [
        'quaternion (x y z w): ' + ' '.join(f(v) for v in rep['quaternion_xyzw']),
        'euler parameters:     ' + ' '.join(f(v) for v in rep['euler_parameters']),
        f'axis-angle:           axis ({", ".join(f(v) for v in aa["axis"])}) '
        f'angle {f(aa["angle"])} {u}',
        f'rotation vector [{u}]: ' + ' '.join(f(v) for v in rep['rotation_vector']),
        'rotation matrix:\n' + rows,
        f'euler angles {ea["sequence"]} [{u}]: ' + ' '.join(f(v) for v in ea['angles'])
        + ('  (gimbal lock: third angle set to 0)' if rep['gimbal_lock'] else ''),
    ]
    return '\n'.join(lines)


def main(argv=None):
    """Run the converter; return the exit code."""
    args = _parser().parse_args(argv)
    try:
        rot.check_sequence(args.sequence)
        q = _input_quaternion(args)
    except rot.RotationError as error:
        print(f'{PROG}: error: {error}', file=sys.stderr)
        return 1
    rep = representations(q, args.sequence, args.degrees)
    print(json.dumps(rep, indent=2) if args.json else _text(rep))
    return 0


if __name__ == '__main__':
    sys.exit(main())
