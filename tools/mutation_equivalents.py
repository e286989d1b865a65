"""
Surviving mutants of ``make mutation`` that are equivalent, and why.

Each entry names the file and function (as mutmut names it: ``x_name`` for a
function, ``xǁClassǁname`` for a method) and the changed source lines, stripped
(``before``: the original lines, ``after``: the mutant's). ``why`` says why no
observable result changes within the documented accuracy. tools/mutation.py
matches survivors against these; one that matches none is reported as a gap.
"""

_FALSY_PREFIX = ("field_error only tests its prefix for truth (`prefix or ...`, `_join`), so "
                 "None and '' name the same field")

EQUIVALENT = [
    # policy.py
    {'file': 'orientation_node/policy.py', 'function': 'x_compose',
     'before': ["raise field_error('', error) from None"],
     'after': ['raise field_error(None, error) from None'], 'why': _FALSY_PREFIX},
    {'file': 'orientation_node/policy.py', 'function': 'x_rotate_points',
     'before': ["raise field_error('', error) from None"],
     'after': ['raise field_error(None, error) from None'], 'why': _FALSY_PREFIX},
    {'file': 'orientation_node/policy.py', 'function': 'x_from_matrix',
     'before': ['return rot.matrix_to_quaternion((values[0:3], values[3:6], values[6:9]), tol)'],
     'after': ['return rot.matrix_to_quaternion((values[0:3], values[3:6], values[6:10]), '
               'tol)'],
     'why': 'the length is checked to be 9 just above, so the slice [6:10] is [6:9]'},
    # conversions.py
    *({'file': 'orientation_node/conversions.py', 'function': 'x_points_to_msgs',
       'before': ['p._check_fields = False'], 'after': [f'p._check_fields = {value}'],
       'why': "rosidl's _check_fields only decides whether later assignments to the "
              'Point are type-checked; nothing assigns to these Points after they are made, '
              'and they equal and serialize like public ones either way (test_conversions)'}
      for value in ('None', 'True')),
    # convert.py
    *({'file': 'orientation_node/convert.py', 'function': 'x__parser',
       'before': ["parser.add_argument('--sequence', default='xyz', help='Euler sequence of the "
                  "output')"],
       'after': [after],
       'why': "policy.sequence reads a missing (None) sequence like an empty one: the Rules' "
              "euler_sequence, 'xyz', the same default"}
      for after in ("parser.add_argument('--sequence', default=None, help='Euler sequence of "
                    "the output')",
                    "parser.add_argument('--sequence', help='Euler sequence of the output')")),
    *({'file': 'orientation_node/convert.py', 'function': 'x_read_input',
       'before': [before], 'after': [before.replace(field, 'None', 1)],
       'why': (_FALSY_PREFIX + '; a whole-argument error (matrix) is named by the library '
               'field when the prefix is falsy, which is the same name')}
      for before, field in (
          ("return policy.from_axis_angle((x, y, z), angle * scale, ''), ''", "''"),
          ("return policy.from_euler_angles(sequence, [a * scale for a in angles], '', rules), "
           "''", "''"),
          ("return policy.from_matrix(args.matrix, 'matrix', rules.normalize_tolerance), ''",
           "'matrix'"))),
    {'file': 'orientation_node/convert.py', 'function': 'x_read_input',
     'before': ["'rotation_vector'), ''"], 'after': ["None), ''"],
     'why': "the library names a rotation-vector error 'rotation_vector' itself, which "
            'field_error keeps when the prefix is falsy: the same message'},
    # parameters.py
    {'file': 'orientation_node/parameters.py', 'function': 'x_descriptor',
     'before': ['d.floating_point_range = [FloatingPointRange(from_value=float(low),',
                'to_value=float(high), step=0.0)]'],
     'after': ['d.floating_point_range = [FloatingPointRange(to_value=float(high), step=0.0)]'],
     'why': "FloatingPointRange's from_value defaults to 0.0, where every floating-point "
            'range of the table starts (normalize_tolerance, tf_rate)'},
    {'file': 'orientation_node/parameters.py', 'function': 'x_descriptor',
     'before': ['to_value=float(high), step=0.0)]'], 'after': ['to_value=float(high), )]'],
     'why': "FloatingPointRange's step defaults to 0.0 (no step), the value given"},
    {'file': 'orientation_node/parameters.py',
     'function': 'xǁ_WholeRequestParameterServiceǁ_set_parameters_callback',
     'before': ['if len(request.parameters) > 1:'], 'after': ['if len(request.parameters) >= 1:'],
     'why': 'one parameter set atomically is that parameter set alone: accepted or refused '
            "with the same reason (a refused one is then tried once more by rclpy's path, "
            'which refuses it the same way)'},
    {'file': 'orientation_node/parameters.py',
     'function': 'xǁ_WholeRequestParameterServiceǁ_set_parameters_callback',
     'before': ['whole = SetParametersResult(successful=False)'],
     'after': ['whole = SetParametersResult(successful=None)'],
     'why': 'only the truth of successful is read (None is falsy, like False), and this '
            'result is never sent'},
    {'file': 'orientation_node/parameters.py', 'function': 'xǁNodeParametersǁ__init__',
     'before': ['self._pending = self.settings'], 'after': ['self._pending = None'],
     'why': 'the first _pending is never read: rclpy calls _commit only after _check '
            'accepted the change, and _check sets _pending first'},
    {'file': 'orientation_node/parameters.py', 'function': 'xǁNodeParametersǁ_check',
     'before': ['return SetParametersResult(successful=False, reason=str(error))'],
     'after': ['return SetParametersResult(reason=str(error))'],
     'why': "SetParametersResult's successful defaults to False, the value given"},
]
