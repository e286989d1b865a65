"""
Math benchmark: each public op of orientation_node.rotation against the floor and the peers.

Per single call, written as a user writes it (``f(a0, a1)``), in one process: interleaved
rounds that each time every op's library call, its floor (bench/floor.py: the same
formula written out by hand, no checks) and its peers once, a sample of about 1 ms each.
Timed in this thread's CPU time (``time.thread_time``), not wall time: on a shared
machine a sample the scheduler interrupts then counts only what ran. Per candidate the
best of the rounds is its time; ours / floor is the median, over the rounds, of the
ratio of the two samples taken side by side in the same round. Peers: transforms3d,
scipy.spatial.transform.Rotation, pyquaternion; each gets its inputs in its own natural
type (numpy arrays where it wants them), conversions of the result excluded.
"""

import math
import statistics
import time
import timeit

import numpy as np
import pyquaternion
from scipy.spatial.transform import Rotation, Slerp
import transforms3d

import floor
import orientation_node.rotation as rot
import orientation_node.transformations as tft

T3 = transforms3d
#: The Euler sequences of the table, one of each kind (extrinsic and intrinsic, Tait-Bryan
#: and proper), with transforms3d's name of each.
EULER = {'xyz': 'sxyz', 'ZYX': 'rzyx', 'zxz': 'szxz', 'ZXZ': 'rzxz'}


def _cases():
    axis = (0.3, -1.2, 0.8)
    angle = 1.1
    uaxis = rot.unit3(axis)
    q = rot.axis_angle_to_quaternion(axis, angle)          # (w, x, y, z)
    q2 = rot.axis_angle_to_quaternion((1.0, 0.2, -0.4), 0.7)
    m = rot.quaternion_to_matrix(q)
    m_np = np.array(m)
    euler = (0.3, -0.5, 1.2)
    p = (1.0, -2.0, 0.5)
    rv = tuple(c * angle for c in uaxis)
    xyzw = np.array([q[1], q[2], q[3], q[0]])
    xyzw2 = np.array([q2[1], q2[2], q2[3], q2[0]])
    q_np, q2_np = np.array(q), np.array(q2)
    pq, pq2 = pyquaternion.Quaternion(*q), pyquaternion.Quaternion(*q2)
    r1, r2 = Rotation.from_quat(xyzw), Rotation.from_quat(xyzw2)
    slerp = Slerp([0.0, 1.0], Rotation.concatenate([r1, r2]))
    rv_np = np.array(rv)
    p_np = np.array(p)
    axis_np = np.array(axis)
    # name: (ours, floor, transforms3d, scipy, pyquaternion); each a (callable, args)
    return {
        'axis_angle_to_matrix': (
            (rot.axis_angle_to_matrix, (axis, angle)), (floor.axis_angle_to_matrix, (axis, angle)),
            (T3.axangles.axangle2mat, (axis, angle)),
            (lambda: Rotation.from_rotvec(rv_np).as_matrix(), ()),
            (lambda: pyquaternion.Quaternion(axis=axis, angle=angle).rotation_matrix, ())),
        'axis_angle_to_quaternion': (
            (rot.axis_angle_to_quaternion, (axis, angle)),
            (floor.axis_angle_to_quaternion, (axis, angle)),
            (T3.quaternions.axangle2quat, (axis, angle)),
            (lambda: Rotation.from_rotvec(rv_np).as_quat(), ()),
            (lambda: pyquaternion.Quaternion(axis=axis, angle=angle), ())),
        'quaternion_to_axis_angle': (
            (rot.quaternion_to_axis_angle, (q,)), (floor.quaternion_to_axis_angle, (q,)),
            (T3.quaternions.quat2axangle, (q_np,)),
            (lambda: r1.as_rotvec(), ()),
            (lambda: (pq.axis, pq.angle), ())),
        'quaternion_to_matrix': (
            (rot.quaternion_to_matrix, (q,)), (floor.quaternion_to_matrix, (q,)),
            (T3.quaternions.quat2mat, (q_np,)),
            (lambda: Rotation.from_quat(xyzw).as_matrix(), ()),
            (lambda: pyquaternion.Quaternion(*q).rotation_matrix, ())),
        'matrix_to_quaternion': (
            (rot.matrix_to_quaternion, (m,)), (floor.matrix_to_quaternion, (m,)),
            (T3.quaternions.mat2quat, (m_np,)),
            (lambda: Rotation.from_matrix(m_np).as_quat(), ()),
            (lambda: pyquaternion.Quaternion(matrix=m_np), ())),
        'matrix_to_axis_angle': (
            (rot.matrix_to_axis_angle, (m,)), (floor.matrix_to_axis_angle, (m,)),
            (T3.axangles.mat2axangle, (m_np,)),
            (lambda: Rotation.from_matrix(m_np).as_rotvec(), ()), None),
        **{f'euler_to_quaternion {seq}': (
            (rot.euler_to_quaternion, (euler, seq)),
            (getattr(floor, f'euler_to_quaternion_{seq}'), (euler,)),
            (T3.euler.euler2quat, (euler[0], euler[1], euler[2], axes)),
            (lambda seq=seq: Rotation.from_euler(seq, euler).as_quat(), ()), None)
            for seq, axes in EULER.items()},
        **{f'quaternion_to_euler {seq}': (
            (rot.quaternion_to_euler, (q, seq)),
            (getattr(floor, f'quaternion_to_euler_{seq}'), (q,)),
            (T3.euler.quat2euler, (q_np, axes)),
            (r1.as_euler, (seq,)), None)
            for seq, axes in EULER.items()},
        'multiply': (
            (rot.multiply, (q, q2)), (floor.multiply, (q, q2)),
            (T3.quaternions.qmult, (q_np, q2_np)),
            (lambda: (r1 * r2).as_quat(), ()), (lambda: pq * pq2, ())),
        'conjugate': (
            (rot.conjugate, (q,)), (floor.conjugate, (q,)),
            (T3.quaternions.qconjugate, (q_np,)), None, (lambda: pq.conjugate, ())),
        'inverse': (
            (rot.inverse, (q,)), (floor.inverse, (q,)),
            (T3.quaternions.qinverse, (q_np,)), (lambda: r1.inv().as_quat(), ()),
            (lambda: pq.inverse, ())),
        'normalize': (
            (rot.normalize, (q,)), (floor.normalize, (q,)), None, None,
            (lambda: pq.normalised, ())),
        'rotate': (
            (rot.rotate, (q, p)), (floor.rotate, (q, p)),
            (T3.quaternions.rotate_vector, (p_np, q_np)), (lambda: r1.apply(p_np), ()),
            (lambda: pq.rotate(p), ())),
        'compose': (
            (rot.compose, (q, q2, 'moving')), (floor.compose, (q, q2)),
            (T3.quaternions.qmult, (q_np, q2_np)), (lambda: (r1 * r2).as_quat(), ()),
            (lambda: (pq * pq2).normalised, ())),
        'slerp': (
            (rot.slerp, (q, q2, 0.3)), (floor.slerp, (q, q2, 0.3)), None,
            (lambda: slerp(0.3).as_quat(), ()),
            (lambda: pyquaternion.Quaternion.slerp(pq, pq2, 0.3), ())),
        'rotation_vector_to_quaternion': (
            (rot.rotation_vector_to_quaternion, (rv,)),
            (floor.rotation_vector_to_quaternion, (rv,)), None,
            (lambda: Rotation.from_rotvec(rv_np).as_quat(), ()), None),
        'quaternion_to_rotation_vector': (
            (rot.quaternion_to_rotation_vector, (q,)),
            (floor.quaternion_to_rotation_vector, (q,)), None,
            (lambda: r1.as_rotvec(), ()), None),
    }, axis_np


PEERS = ('ours', 'floor', 'transforms3d', 'scipy', 'pyquaternion')
#: The clock of every sample: this thread's CPU time (see the module's docstring).
CLOCK = time.thread_time


def _time(func, args, number):
    """Return seconds per call of ``func(*args)``, the call written out (``f(a0, a1)``)."""
    names = {f'a{i}': arg for i, arg in enumerate(args)}
    timer = timeit.Timer(f'f({", ".join(names)})', globals={'f': func, **names}, timer=CLOCK)
    return timer.timeit(number) / number


def _best_of(cases, rounds, budget):
    """
    Return ({op: {peer: best seconds per call}}, {op: [ours / floor per round]}).

    ``cases`` is {op: {peer: (func, args)}}. The rounds are the outer loop: each round
    times every op and peer once (a sample of about ``budget`` seconds each), so the
    samples of one op are spread over the whole run, and an op's own sample and its
    floor's are taken one right after the other. The ratios are those pairs' (an op
    without a floor has none).
    """
    numbers = {}
    for name, peers in cases.items():
        for peer, (func, args) in peers.items():
            func(*args)
            numbers[name, peer] = max(50, int(budget / max(_time(func, args, 200), 1e-9)))
    best = {name: {peer: math.inf for peer in peers} for name, peers in cases.items()}
    ratios = {name: [] for name, peers in cases.items() if 'floor' in peers}
    for _ in range(rounds):
        for name, peers in cases.items():
            sample = {}
            for peer, (func, args) in peers.items():
                sample[peer] = _time(func, args, numbers[name, peer])
                best[name][peer] = min(best[name][peer], sample[peer])
            if name in ratios:
                ratios[name].append(sample['ours'] / sample['floor'])
    return best, ratios


def run(rounds=61, budget=0.001):
    """
    Return {op: {peer: seconds per call, 'ours/floor': ratio}} of ``rounds`` rounds.

    The times are the best of the rounds, the ratio the median of the rounds' own.
    """
    cases, _ = _cases()
    best, ratios = _best_of({name: {peer: cand for peer, cand in zip(PEERS, candidates)
                                    if cand is not None}
                             for name, candidates in cases.items()}, rounds, budget)
    for name, r in ratios.items():
        best[name]['ours/floor'] = statistics.median(r)
    return best


def table(results):
    """Return the markdown table of the math results."""
    lines = ['| op | ours [ns] | floor [ns] | ours / floor | transforms3d / ours | '
             'scipy / ours | pyquaternion / ours |', '|---|---:|---:|---:|---:|---:|---:|']
    for name, r in results.items():
        ours = r['ours']

        def ratio(peer):
            return f'{r[peer] / ours:.1f}x' if peer in r else '—'
        op, _, seq = name.partition(' ')
        label = f'`{op}` {seq}'.rstrip()
        lines.append(f'| {label} | {ours * 1e9:.0f} | {r["floor"] * 1e9:.0f} | '
                     f'{r["ours/floor"]:.2f} | {ratio("transforms3d")} | {ratio("scipy")} | '
                     f'{ratio("pyquaternion")} |')
    return '\n'.join(lines)


def import_time(python, runs=7):
    """Return the best time [s] of ``import orientation_node.rotation`` in a fresh interpreter."""
    import subprocess
    code = ('import time; t = time.perf_counter(); import orientation_node.rotation; '
            'print(time.perf_counter() - t)')
    best = math.inf
    for _ in range(runs):
        out = subprocess.run([python, '-c', code], capture_output=True, text=True, check=True)
        best = min(best, float(out.stdout))
    return best


def _t3_xyzw(q):
    """Reorder transforms3d's w, x, y, z to x, y, z, w, as tf_transformations does."""
    w, x, y, z = q
    return x, y, z, w


def _t3_quaternion_from_euler(ai, aj, ak, axes='sxyz'):
    return _t3_xyzw(T3.euler.euler2quat(ai, aj, ak, axes=axes))


def _t3_euler_from_quaternion(q, axes='sxyz'):
    x, y, z, w = q
    return T3.euler.mat2euler(T3.quaternions.quat2mat((w, x, y, z)), axes=axes)


def _t3_quaternion_multiply(q1, q0):
    x0, y0, z0, w0 = q0
    x1, y1, z1, w1 = q1
    return _t3_xyzw(T3.quaternions.qmult((w1, x1, y1, z1), (w0, x0, y0, z0)))


def _t3_quaternion_matrix(q):
    x, y, z, w = q
    return T3.affines.compose((0.0, 0.0, 0.0), T3.quaternions.quat2mat((w, x, y, z)),
                              (1.0, 1.0, 1.0))


def tf_cases():
    """Return {op: (ours, transforms3d)}: tf_transformations-style calls, x, y, z, w."""
    q = [0.1, -0.3, 0.2, 0.9273618495495704]
    q2 = [0.3, 0.1, -0.5, 0.806225774829855]
    return {
        'quaternion_from_euler': ((tft.quaternion_from_euler, (0.3, -0.5, 1.2)),
                                  (_t3_quaternion_from_euler, (0.3, -0.5, 1.2))),
        'euler_from_quaternion': ((tft.euler_from_quaternion, (q,)),
                                  (_t3_euler_from_quaternion, (q,))),
        'quaternion_multiply': ((tft.quaternion_multiply, (q, q2)),
                                (_t3_quaternion_multiply, (q, q2))),
        'quaternion_matrix': ((tft.quaternion_matrix, (q,)), (_t3_quaternion_matrix, (q,))),
    }


def run_tf(rounds=21, budget=0.002):
    """Return {op: {'ours': s, 'transforms3d': s}} for the tf_transformations-style calls."""
    return _best_of({name: dict(zip(('ours', 'transforms3d'), candidates))
                     for name, candidates in tf_cases().items()}, rounds, budget)[0]


def tf_table(results):
    """Return the markdown table of the tf_transformations-style results."""
    lines = ['| call | orientation_node.transformations [ns] | '
             'transforms3d as tf_transformations calls it [ns] | transforms3d / ours |',
             '|---|---:|---:|---:|']
    for name, r in results.items():
        lines.append(f'| `{name}` | {r["ours"] * 1e9:.0f} | {r["transforms3d"] * 1e9:.0f} | '
                     f'{r["transforms3d"] / r["ours"]:.1f}x |')
    return '\n'.join(lines)


if __name__ == '__main__':
    print(table(run()))
    print(tf_table(run_tf()))
