"""
align_vectors (Wahba's problem) against scipy, a 50-digit solution, known values and its rules.

The reference is scipy's ``Rotation.align_vectors`` (SVD of B, Kabsch/Markley 1988;
scipy pinned in requirements.txt, imported by the tests only): it shares nothing with
the q-method but the problem. Its conventions, as they meet this library's:
``align_vectors(a, b)`` finds the rotation taking ``b`` onto ``a`` (here
``align_vectors(targets, sources)``: the same order); its quaternions are scalar last
(``as_quat()`` is x, y, z, w); its weights multiply the same squared residuals (its loss
has a factor 1/2, which moves nothing); an infinite weight makes its pair a constraint
(the primary vector), which this library does not take (weights are finite: the limit
of a growing weight is that answer); its sensitivity matrix is the covariance for
weights ``1 / σᵢ²`` times their mean; it warns but answers where the pairs are all
parallel, where this library refuses. Results are compared as the angle of the
rotation between them (q and -q are one rotation).

Where the pairs barely determine the rotation, both methods carry rounding errors of
order ``ε κ`` (``ε`` = 2⁻⁵², ``κ = Σ wᵢ |tᵢ| |sᵢ| / (λ₁ - λ₂)``, the inverse of the relative
eigenvalue gap that ``tol`` bounds): the agreement to 1e-12 rad holds for ``κ <= 1000``
and is ``5 ε κ`` beyond, and a 50-digit solution of the same float inputs
(test/exact.py) shows both within ``3 ε κ`` of it. Seeded randomness only. No ROS.
"""

import math
import random

import numpy
import pytest
from scipy.spatial.transform import Rotation

import exact as X
import orientation_node.rotation as rot
from orientation_node.rotation import align_vectors, ALIGNMENT_TOLERANCE, RotationError

EPS = 2.0 ** -52
#: The largest κ at which align_vectors and scipy agree to 1e-12 rad: 6 ε κ (module docstring).
WELL_CONDITIONED = 750.0
S = math.sqrt(0.5)


def _scipy(targets, sources, weights=None):
    """Return scipy's rotation taking sources onto targets as (w, x, y, z), and its rssd."""
    r, rssd = Rotation.align_vectors(targets, sources, weights)
    x, y, z, w = r.as_quat()   # scalar last
    return (float(w), float(x), float(y), float(z)), float(rssd)


def _angle(q, p):
    """Return the angle [rad] of the rotation between unit quaternions q and p (-p is p)."""
    q, p = numpy.asarray(q, dtype=float), numpy.asarray(p, dtype=float)
    if q @ p < 0.0:
        p = -p
    # the angle between the 4-vectors is half the rotation's: 4 atan2(|q - p|, |q + p|)
    return 4.0 * math.atan2(numpy.linalg.norm(q - p), numpy.linalg.norm(q + p))


def _svd(targets, sources, weights):
    """Return (B's singular values, d = det U det V) of B = Σ wᵢ tᵢ sᵢᵀ, by numpy's LAPACK."""
    t, s = numpy.asarray(targets, dtype=float), numpy.asarray(sources, dtype=float)
    u, sv, vt = numpy.linalg.svd((numpy.asarray(weights, dtype=float)[:, None] * t).T @ s)
    return sv, float(numpy.sign(numpy.linalg.det(u) * numpy.linalg.det(vt)))


def _kappa(targets, sources, weights):
    """
    Return κ = Σ wᵢ |tᵢ| |sᵢ| / (λ₁ - λ₂), the inverse of align_vectors' relative gap.

    K's eigenvalues are s₁ + s₂ + d s₃, s₁ - s₂ - d s₃, ... of B's singular values (Markley
    1988): λ₁ - λ₂ = 2 (s₂ + d s₃).
    """
    sv, d = _svd(targets, sources, weights)
    scale = sum(w * math.hypot(*t) * math.hypot(*s)
                for w, t, s in zip(weights, targets, sources))
    return scale / (2.0 * (sv[1] + d * sv[2]))


def _rssd(targets, sources, weights, m):
    t = numpy.asarray(targets, dtype=float)
    s = numpy.asarray(sources, dtype=float)
    r = t - s @ numpy.asarray(m).T
    return math.sqrt(float(numpy.sum(numpy.asarray(weights) * numpy.sum(r * r, axis=1))))


def _random_rotation(rng):
    return rot.normalize([rng.gauss(0.0, 1.0) for _ in range(4)])


def _noisy_set(rng, count, noise):
    q = _random_rotation(rng)
    sources = [[rng.gauss(0.0, 1.0) for _ in range(3)] for _ in range(count)]
    targets = [[c + rng.gauss(0.0, noise) for c in p] for p in rot.rotate_many(q, sources)]
    weights = [rng.uniform(0.1, 10.0) for _ in range(count)]
    return q, targets, sources, weights


def _agrees_with_scipy(targets, sources, weights):
    """Assert align_vectors' rotation and rssd against scipy's; return κ and the angle."""
    ones = [1.0] * len(targets) if weights is None else weights
    kappa = _kappa(targets, sources, ones)
    q, rssd, _ = align_vectors(targets, sources, weights)
    p, scipy_rssd = _scipy(targets, sources, weights)
    angle = _angle(q, p)
    assert rot.is_unit(q, 1e-15) and q[0] >= 0.0
    # the residual: align_vectors sums the residuals themselves, scipy takes
    # Σ wᵢ (|tᵢ|² + |sᵢ|²) - 2 Σ sᵢ (its singular values), which loses about the square root
    # of ε times that sum to cancellation (scipy's rssd of a near-exact fit is that noise)
    direct = _rssd(targets, sources, ones, rot.quaternion_to_matrix(p))
    assert rssd == pytest.approx(direct, rel=1e-9, abs=1e-13)
    total = sum(w * (numpy.dot(t, t) + numpy.dot(s, s))
                for w, t, s in zip(ones, targets, sources))
    assert abs(rssd - scipy_rssd) <= 1e-9 * rssd + 4.0 * math.sqrt(EPS * total)
    return kappa, angle


@pytest.mark.parametrize('seed', range(60))
def test_agrees_with_scipy_on_seeded_weighted_noisy_sets(seed):
    rng = random.Random(seed)
    count = rng.choice([3, 4, 5, 10, 20, 200])
    noise = rng.choice([0.0, 1e-9, 1e-6, 0.01, 0.3])
    _, targets, sources, weights = _noisy_set(rng, count, noise)
    if seed % 4 == 0:
        weights = None   # all 1, in both
    elif seed % 4 == 1:
        weights[0] = 0.0   # a pair that does not count, in both
    kappa, angle = _agrees_with_scipy(targets, sources, weights)
    assert kappa <= WELL_CONDITIONED
    assert angle < 1e-12


@pytest.mark.parametrize('count', [1000, 5000])
@pytest.mark.parametrize('noise', [0.0, 0.01])
def test_agrees_with_scipy_on_many_vectors(count, noise):
    rng = random.Random(count + int(noise * 100))
    _, targets, sources, weights = _noisy_set(rng, count, noise)
    kappa, angle = _agrees_with_scipy(targets, sources, weights)
    assert kappa <= WELL_CONDITIONED
    assert angle < 1e-12


@pytest.mark.parametrize('seed', range(30))
def test_agrees_with_scipy_on_two_and_three_pairs(seed):
    rng = random.Random(400 + seed)
    _, targets, sources, weights = _noisy_set(rng, 2 + seed % 2, rng.choice([0.0, 1e-3, 0.1]))
    kappa, angle = _agrees_with_scipy(targets, sources, weights)
    # two random pairs may be close to parallel (seed 22: κ 812)
    assert angle <= (1e-12 if kappa <= WELL_CONDITIONED else 6.0 * EPS * kappa)


@pytest.mark.parametrize('seed', range(20))
def test_one_pair_is_scipys_shortest_rotation(seed):
    # scipy's single pair is its shortest rotation too; lengths need not match
    rng = random.Random(500 + seed)
    source = [rng.gauss(0.0, 1.0) for _ in range(3)]
    target = [rng.gauss(0.0, 2.0) for _ in range(3)]
    weight = rng.uniform(0.1, 10.0)
    q, rssd, cov = align_vectors([target], [source], [weight])
    p, scipy_rssd = _scipy([target], [source], [weight])
    assert _angle(q, p) < 1e-12
    assert X.q_error(q, X.shortest_q(source, target)) < 1e-15
    assert cov is None
    # both weigh the one residual, |t| - |s| along t's direction
    assert rssd == pytest.approx(scipy_rssd, rel=1e-9, abs=1e-12)
    assert rssd == pytest.approx(math.sqrt(weight) * abs(math.hypot(*target)
                                                         - math.hypot(*source)), rel=1e-12)


@pytest.mark.parametrize('distance', [1e-4, 1e-6, 1e-8])
def test_a_nearly_antiparallel_pair_is_as_certain_as_its_axis(distance):
    # δ rad short of antiparallel the axis is the cross product of two nearly opposite
    # vectors: the float inputs fix it to about ε / δ (rotation_between's docstring), and
    # both are within 6 ε / δ of the exact answer (scipy's branch for π - θ < 1e-3)
    worst = 0.0
    for seed in range(10):
        rng = random.Random(seed)
        source = [rng.gauss(0.0, 1.0) for _ in range(3)]
        turn = [rng.gauss(0.0, 1.0) for _ in range(3)]
        nudge = rot.rotation_vector_to_quaternion([c * distance / math.hypot(*turn)
                                                   for c in turn])
        target = [-2.0 * c for c in rot.rotate(nudge, source)]
        best = X.shortest_q(source, target)
        q = align_vectors([target], [source]).rotation
        p, _ = _scipy([target], [source])
        assert X.q_error(q, best) <= 6.0 * EPS / distance
        assert X.q_error(p, best) <= 6.0 * EPS / distance
        worst = max(worst, _angle(q, p))
    assert 1e-12 < worst <= 12.0 * EPS / distance   # beyond 1e-12, by the data alone


@pytest.mark.parametrize('source', [(0.0, 0.0, 1.0), (0.3, -0.4, 1.2), (0.0, 1.0, 0.0),
                                    (1.0, 2.0, 3.0), (-5.0, 0.1, 0.2)])
def test_an_antiparallel_pair_is_the_half_turn_scipy_chooses(source):
    # every half turn about an axis normal to the pair is shortest; both take the one about
    # source × e, e the axis of the source's smallest component (rotation_between)
    target = [-2.0 * c for c in source]
    q, rssd, _ = align_vectors([target], [source])
    p, scipy_rssd = _scipy([target], [source])
    assert _angle(q, p) < 1e-15
    assert q[0] == 0.0 and rssd == pytest.approx(scipy_rssd, rel=1e-15)
    turned = numpy.asarray(rot.rotate(q, source))
    assert numpy.allclose(turned, -numpy.asarray(source), rtol=0.0, atol=1e-15)


def test_a_growing_weight_tends_to_scipys_infinite_weight():
    # scipy takes weight inf as a constraint (its primary vector, aligned exactly, the
    # rest fitted about it); this library's weights are finite, and its answer for a
    # growing weight W tends to that one as 1/W, agreeing with scipy's for the same W
    rng = random.Random(17)
    _, targets, sources, _ = _noisy_set(rng, 3, 0.01)
    with pytest.raises(RotationError, match=r'^weights\[0\] inf is not finite$'):
        align_vectors(targets, sources, [math.inf, 1.0, 1.0])
    primary, _ = _scipy(targets, sources, [math.inf, 1.0, 1.0])
    scaled = []
    for big in (1e2, 1e3, 1e4, 1e5):
        weights = [big, 1.0, 1.0]
        kappa, angle = _agrees_with_scipy(targets, sources, weights)
        assert angle <= (1e-12 if kappa <= WELL_CONDITIONED else 6.0 * EPS * kappa)
        scaled.append(_angle(align_vectors(targets, sources, weights).rotation, primary) * big)
    # the distance to the constrained answer is c / W + O(1 / W²)
    assert scaled[0] > 1e-3
    assert scaled[1:] == pytest.approx(scaled[:-1], rel=0.05)


def test_the_covariance_is_scipys_sensitivity_over_the_mean_weight():
    # scipy's sensitivity matrix times the harmonic mean of the variances is the
    # covariance: with weights 1 / σᵢ², sensitivity = covariance × mean(weights). Both
    # are first-order: the same where the pairs fit exactly (scipy evaluates Markley's
    # 1993 formula at B, this library at the fitted vectors; noise moves them apart)
    rng = random.Random(23)
    for noise, tolerance in ((0.0, 1e-12), (0.01, 0.05)):
        _, targets, sources, weights = _noisy_set(rng, 6, noise)
        _, _, sensitivity = Rotation.align_vectors(targets, sources, weights,
                                                   return_sensitivity=True)
        cov = numpy.asarray(align_vectors(targets, sources, weights).covariance)
        scale = numpy.abs(sensitivity).max()
        assert numpy.abs(cov * numpy.mean(weights) - sensitivity).max() <= tolerance * scale


def _near_degenerate(kind, rng, size):
    """
    Return (targets, sources, weights) that barely determine the rotation, by ``size``.

    ``pair``: two pairs ``size`` rad apart; ``cone``: 3 to 100 pairs within a cone of that
    half-angle; ``weights``: two or three orthogonal pairs, one weighted ``1 / size²``
    times the others. In generic orientations (not along the axes), targets with noise
    well below ``size``.
    """
    if kind == 'pair':
        sources = [(1.0, 0.0, 0.0), (math.cos(size), math.sin(size), 0.0)]
        weights = [1.0, rng.uniform(0.5, 2.0)]
    elif kind == 'cone':
        sources = []
        for _ in range(rng.choice([3, 10, 100])):
            turn, off = rng.uniform(0.0, 2.0 * math.pi), size * rng.uniform(0.2, 1.0)
            sources.append((math.cos(off), math.sin(off) * math.cos(turn),
                            math.sin(off) * math.sin(turn)))
        weights = [rng.uniform(0.1, 10.0) for _ in sources]
    else:
        sources = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)][:rng.choice([2, 3])]
        weights = [1.0 / size ** 2] + [1.0] * (len(sources) - 1)
    sources = rot.rotate_many(_random_rotation(rng), sources)
    noise = rng.choice([0.0, 0.01]) * size
    targets = [[c + rng.gauss(0.0, noise) for c in v]
               for v in rot.rotate_many(_random_rotation(rng), sources)]
    return targets, sources, weights


def test_near_degenerate_sets_agree_to_their_conditioning_on_both_sides_of_1e_12():
    """
    Both are off the exact answer by a few ε κ: a conditioning limit, not a bug.

    The exact answer is the 50-digit solution of the same float inputs (test/exact.py):
    align_vectors within 6 ε κ of it, scipy within 4 ε κ, the two within 6 ε κ of each
    other, so within 1e-12 rad for κ <= 750; beyond, 1e-12 is not met by every set (nor
    by scipy against the exact answer). (Measured over 300 such sets: 5.0, 2.7 and 5.4
    at most; scipy is typically 5 to 10 times closer to the exact answer.)
    """
    beyond = []
    for index in range(60):
        kind = ('pair', 'cone', 'weights')[index % 3]
        rng = random.Random(600 + index)
        size = 10.0 ** -(0.5 + 4.0 * rng.random())   # κ from about 10 to 1e9
        targets, sources, weights = _near_degenerate(kind, rng, size)
        kappa = _kappa(targets, sources, weights)
        q = align_vectors(targets, sources, weights).rotation
        p, _ = _scipy(targets, sources, weights)
        best, largest = X.wahba_q(targets, sources, weights, q)
        sv, d = _svd(targets, sources, weights)
        assert float(largest) == pytest.approx(sv[0] + sv[1] + d * sv[2], rel=1e-9)   # λ₁
        ours, theirs, between = X.q_error(q, best), X.q_error(p, best), _angle(q, p)
        assert ours <= 6.0 * EPS * kappa, (kind, kappa, ours)
        assert theirs <= 4.0 * EPS * kappa, (kind, kappa, theirs)
        assert between <= 6.0 * EPS * kappa, (kind, kappa, between)
        if kappa <= WELL_CONDITIONED:
            assert between < 1e-12, (kind, kappa, between)
        else:
            beyond.append((between, theirs))
    assert len(beyond) >= 30
    assert max(b for b, _ in beyond) > 1e-10 and max(t for _, t in beyond) > 1e-11


@pytest.mark.parametrize('seed', range(10))
def test_exact_pairs_give_the_rotation_back(seed):
    rng = random.Random(100 + seed)
    q_true, targets, sources, _ = _noisy_set(rng, rng.choice([2, 4, 30]), 0.0)
    q, rssd, _ = align_vectors(targets, sources)
    # the q-method's rounding error is about 1e-16 times λ₁ / (λ₁ - λ₂), which random pairs
    # keep below a few hundred (a well-spread set: the next test)
    assert rot.angular_distance(q, q_true) < 1e-13
    assert rssd < 1e-13 * len(sources)
    # q and -q are one rotation: the answer is the canonical one of the pair
    assert q == rot.canonical(q)
    assert q == pytest.approx(rot.canonical(q_true), abs=1e-13)


@pytest.mark.parametrize('seed', range(10))
def test_a_well_spread_set_is_exact_to_rounding(seed):
    # three orthogonal pairs: λ₁ / (λ₁ - λ₂) is 3/2 (module docstring)
    q_true = _random_rotation(random.Random(200 + seed))
    sources = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    q, _, _ = align_vectors(rot.rotate_many(q_true, sources), sources)
    assert rot.angular_distance(q, q_true) < 2e-15


def test_the_rssd_is_the_least_weighted_sum():
    rng = random.Random(7)
    _, targets, sources, weights = _noisy_set(rng, 6, 0.2)
    q, rssd, _ = align_vectors(targets, sources, weights)
    for _ in range(50):
        nudge = rot.rotation_vector_to_quaternion([rng.gauss(0.0, 1e-3) for _ in range(3)])
        other = rot.multiply(nudge, q)
        assert _rssd(targets, sources, weights, rot.quaternion_to_matrix(other)) > rssd


@pytest.mark.parametrize('targets, sources, expected', [
    # 90° about z: x -> y, y -> -x
    ([(0, 1, 0), (-1, 0, 0)], [(1, 0, 0), (0, 1, 0)], (S, 0.0, 0.0, S)),
    # upside down (π about x): y -> -y, z -> -z
    ([(0, -1, 0), (0, 0, -1)], [(0, 1, 0), (0, 0, 1)], (0.0, 1.0, 0.0, 0.0)),
    # 120° about (1, 1, 1): x -> y -> z -> x
    ([(0, 1, 0), (0, 0, 1), (1, 0, 0)], [(1, 0, 0), (0, 1, 0), (0, 0, 1)],
     (0.5, 0.5, 0.5, 0.5)),
    # the identity; lengths do not have to match
    ([(2, 0, 0), (0, 0, 3)], [(1, 0, 0), (0, 0, 1)], (1.0, 0.0, 0.0, 0.0)),
])
def test_known_values(targets, sources, expected):
    q, _, _ = align_vectors(targets, sources)
    assert q == pytest.approx(expected, abs=1e-15)


def test_one_pair_is_the_shortest_rotation_and_has_no_covariance():
    q, rssd, cov = align_vectors([(0.0, 0.0, 2.0)], [(1.0, 0.0, 0.0)], [4.0])
    assert q == rot.rotation_between((1.0, 0.0, 0.0), (0.0, 0.0, 2.0))
    assert rssd == pytest.approx(2.0 * 1.0)   # sqrt(4) * | 2 - 1 |
    assert cov is None
    # antiparallel: the documented half-turn of rotation_between
    assert align_vectors([(0, 0, -1)], [(0, 0, 1)]).rotation == (0.0, 0.0, 1.0, 0.0)


def test_two_pairs_that_disagree_split_the_difference_by_weight():
    # sources x and y; targets x and y turned by +a and -a about z: the two cannot both be met
    a = 0.1
    targets = [(1.0, 0.0, 0.0), (-math.sin(a), math.cos(a), 0.0)]
    sources = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
    q, rssd, _ = align_vectors(targets, sources)
    assert rot.quaternion_to_rotation_vector(q) == pytest.approx((0.0, 0.0, a / 2), abs=1e-15)
    q, _, _ = align_vectors(targets, sources, [1.0, 3.0])
    assert _angle(q, _scipy(targets, sources, [1.0, 3.0])[0]) < 1e-15
    assert rot.quaternion_to_rotation_vector(q)[2] == pytest.approx(0.75 * a, rel=1e-3)


def _pair_at(alpha):
    """Return (targets, sources): two unit pairs alpha apart, turned by a fixed rotation."""
    sources = [(1.0, 0.0, 0.0), (math.cos(alpha), math.sin(alpha), 0.0)]
    q = rot.euler_to_quaternion((0.3, -0.2, 1.0), 'xyz')
    return rot.rotate_many(q, sources), sources


def test_nearly_parallel_pairs_on_both_sides_of_the_tolerance():
    # for two unit pairs alpha apart the relative gap is 2 sin²(alpha/2)
    def alpha(gap):
        return 2.0 * math.asin(math.sqrt(gap / 2.0))
    targets, sources = _pair_at(alpha(2.0 * ALIGNMENT_TOLERANCE))
    q, _, cov = align_vectors(targets, sources)
    # accepted, and as accurate as B lets any method be: about 1e-16 / gap
    error = rot.angular_distance(q, rot.euler_to_quaternion((0.3, -0.2, 1.0), 'xyz'))
    assert error < 1e-16 / (2.0 * ALIGNMENT_TOLERANCE) * 10
    assert max(cov[i][i] for i in range(3)) > 1e9   # about the near-common axis
    targets, sources = _pair_at(alpha(0.5 * ALIGNMENT_TOLERANCE))
    with pytest.raises(RotationError, match='sources are all parallel'):
        align_vectors(targets, sources)
    # the tolerance is a keyword, as the library's others are
    assert align_vectors(targets, sources, tol=0.25 * ALIGNMENT_TOLERANCE)
    with pytest.raises(RotationError, match='parallel'):
        align_vectors(*_pair_at(0.1), tol=0.01)


@pytest.mark.parametrize('targets, sources, weights, field, text', [
    ([(1, 0, 0), (2, 0, 0)], [(0, 1, 0), (0, 3, 0)], None, 'sources', 'are all parallel'),
    ([(1, 0, 0), (-2, 0, 0)], [(0, 1, 0), (0, -3, 0)], None, 'sources', 'are all parallel'),
    # the sources span a plane, the targets do not: no rotation maps one onto the other
    ([(0, 0, 1), (0, 0, 1)], [(1, 0, 0), (0, 1, 0)], None, 'targets', 'are all parallel'),
    # a zero weight leaves two parallel pairs
    ([(1, 0, 0), (0, 1, 0), (1, 0, 0)], [(1, 0, 0), (0, 1, 0), (1, 0, 0)], [1, 0, 1],
     'sources', 'are all parallel'),
    ([(1, 0, 0), (0, 1, 0)], [(1, 0, 0), (0, 1, 0)], [0, 0], 'weights', 'are all zero'),
])
def test_sets_that_do_not_determine_the_rotation_are_refused(targets, sources, weights,
                                                             field, text):
    with pytest.raises(RotationError) as caught:
        align_vectors(targets, sources, weights)
    assert caught.value.field == field
    assert text in str(caught.value)
    assert '\n' not in str(caught.value)


@pytest.mark.parametrize('call, text', [
    (lambda: align_vectors([], []), 'targets must hold at least one vector, got none'),
    (lambda: align_vectors([(1, 0, 0)], [(1, 0, 0), (0, 1, 0)]),
     'sources must have as many vectors as targets (1), got 2'),
    (lambda: align_vectors([(1, 0, 0)], [(1, 0, 0)], [1, 2]),
     'weights must have 1 elements (one per pair), got 2'),
    (lambda: align_vectors([(1, 0, 0), (0, 1, 0)], [(1, 0, 0), (0, 1, 0)], [1, -1]),
     'weights[1] -1.0 is negative'),
    (lambda: align_vectors([(1, 0, 0), (0, 1, 0)], [(1, 0, 0), (0, 1, 0)], [1, math.nan]),
     'weights[1] nan is not finite'),
    (lambda: align_vectors([(1, 0, 0), (0, math.inf, 0)], [(1, 0, 0), (0, 1, 0)]),
     'targets[1] (0.0, inf, 0.0) is not finite'),
    (lambda: align_vectors([(1, 0, 0), (0, 1, 0)], [(1, 0, 0), (0, 0, 0)]),
     'sources[1] (0.0, 0.0, 0.0) is zero: it has no direction'),
    (lambda: align_vectors([(1, 0, 0), (0, 1)], [(1, 0, 0), (0, 1, 0)]),
     'targets[1] must have 3 elements, got 2'),
    (lambda: align_vectors('xyz', [(1, 0, 0)]), "targets must be a sequence of 3-vectors, got "
     "'xyz'"),
    (lambda: align_vectors([(1, 0, 0)], [(1, 0, 0)], tol=-1.0), 'tol -1.0 is negative'),
])
def test_wrong_arguments_are_refused_naming_them(call, text):
    with pytest.raises(RotationError) as caught:
        call()
    assert str(caught.value) == text


def test_a_zero_vector_with_zero_weight_is_left_out():
    q, _, _ = align_vectors([(0, 1, 0), (-1, 0, 0), (0, 0, 0)],
                            [(1, 0, 0), (0, 1, 0), (5, 5, 5)], [1, 1, 0])
    assert q == pytest.approx((S, 0.0, 0.0, S), abs=1e-15)


def test_huge_and_tiny_vectors_and_weights_give_the_same_rotation():
    rng = random.Random(3)
    _, targets, sources, weights = _noisy_set(rng, 5, 0.1)
    q, rssd, cov = align_vectors(targets, sources, weights)
    for scale in (1e-150, 1e150):
        big_t = [[c * scale for c in v] for v in targets]
        big_s = [[c * scale for c in v] for v in sources]
        q2, rssd2, cov2 = align_vectors(big_t, big_s, weights)
        assert rot.angular_distance(q, q2) < 1e-14
        assert rssd2 == pytest.approx(rssd * scale, rel=1e-12)
        assert numpy.allclose(cov2, numpy.asarray(cov) / scale ** 2, rtol=1e-12, atol=0.0)
    q3, rssd3, cov3 = align_vectors(targets, sources, [w * 1e300 for w in weights])
    assert rot.angular_distance(q, q3) < 1e-14
    assert rssd3 == pytest.approx(rssd * 1e150, rel=1e-12)


def test_the_covariance_is_the_inverse_fisher_information():
    rng = random.Random(11)
    _, targets, sources, weights = _noisy_set(rng, 7, 0.05)
    q, _, cov = align_vectors(targets, sources, weights)
    u = numpy.asarray(rot.rotate_many(q, sources))
    f = sum(w * (numpy.dot(ui, ui) * numpy.eye(3) - numpy.outer(ui, ui))
            for w, ui in zip(weights, u))
    assert numpy.allclose(cov, numpy.linalg.inv(f), rtol=1e-12, atol=0.0)
    assert numpy.allclose(cov, numpy.asarray(cov).T, rtol=0.0, atol=0.0)


def test_the_covariance_is_what_noise_of_variance_one_over_w_gives():
    # Monte Carlo: isotropic noise of variance 1/wᵢ per axis on each target; the spread
    # of the recovered rotation about the true one, against the covariance it states
    rng = random.Random(5)
    q_true = _random_rotation(rng)
    sources = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.6, 0.0, 0.8)]
    sigmas = [0.01, 0.02, 0.005]
    weights = [1.0 / s ** 2 for s in sigmas]
    clean = rot.rotate_many(q_true, sources)
    errors = []
    for _ in range(3000):
        targets = [[c + rng.gauss(0.0, s) for c in v] for v, s in zip(clean, sigmas)]
        q, _, cov = align_vectors(targets, sources, weights)
        # R_true = exp(θ×) R: θ = rotation vector of q_true ⊗ q⁻¹
        errors.append(rot.quaternion_to_rotation_vector(rot.multiply(q_true, rot.inverse(q))))
    empirical = numpy.cov(numpy.asarray(errors).T)
    stated = numpy.asarray(cov)
    assert numpy.linalg.norm(empirical - stated) < 0.1 * numpy.linalg.norm(stated)
    # a covariance half or twice as large would be far outside that
    assert numpy.linalg.norm(empirical - 2 * stated) > 0.5 * numpy.linalg.norm(stated)


def test_numpy_arrays_and_iterators_are_read_as_their_lists():
    rng = random.Random(9)
    _, targets, sources, weights = _noisy_set(rng, 4, 0.1)
    expected = align_vectors(targets, sources, weights)
    assert align_vectors(numpy.asarray(targets), numpy.asarray(sources),
                         numpy.asarray(weights)) == expected
    assert align_vectors(iter(targets), (tuple(s) for s in sources), iter(weights)) == expected


@pytest.mark.parametrize('scale', [1.7e308, 1e200, 1e-150])
def test_vectors_at_the_float_limits_give_the_unit_answer(scale):
    # (test_rotation_overflow.py's sweep covers rotation.__all__; this is its case here)
    sources = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
    targets = [(0.0, 1.0, 0.0), (-1.0, 0.0, 0.0)]
    q, rssd, cov = align_vectors([[c * scale for c in v] for v in targets],
                                 [[c * scale for c in v] for v in sources])
    assert q == pytest.approx((S, 0.0, 0.0, S), abs=1e-15)
    assert rssd == 0.0
    assert all(math.isfinite(c) for row in cov for c in row)
    q, rssd, _ = align_vectors(targets, sources, [1.7e308, 1.7e308])
    assert q == pytest.approx((S, 0.0, 0.0, S), abs=1e-15) and rssd == 0.0


def test_a_covariance_beyond_the_floats_is_refused_by_type():
    # subnormal vectors: the variance, about 1 / |v|², exceeds the floats
    with pytest.raises(rot.RotationOverflowError, match='beyond the float range'):
        align_vectors([(0, 1e-320, 0), (-1e-320, 0, 0)], [(1e-320, 0, 0), (0, 1e-320, 0)])
