"""The wave fronts drawn on the space-time map: straight lines at each strand's wave speed
from every drive to the far terminal, continuous round the loop's ends. The expected
arrival times are distance / speed, worked by hand."""
import pytest

from conveyor_calc.formats.dynamic_plots import front_segments

C = {"carry": 500.0, "return": 1000.0}
# a 1000 m loop from the take-up: return strand 0..500 m to the tail, carry 500..990 m to the
# head, the head pulleys 990..1000 m (back at the take-up)


def _check_continuous(segs):
    for (n1, a1, b1, t0a, t1a), (n2, a2, b2, t0b, t1b) in zip(segs, segs[1:]):
        if t0b == 0.0:  # the next front, from the drive again
            continue
        assert t0b == pytest.approx(t1a)
        assert a2 % 1000.0 == pytest.approx(b1 % 1000.0)


def test_head_drive_fronts_reach_the_tail_both_ways():
    segs = front_segments([995.0], 500.0, 990.0, 1000.0, C, 0.0, 10.0)
    for name, a, b, t0, t1 in segs:
        assert (t1 - t0) == pytest.approx(abs(b - a) / C[name])
    _check_continuous(segs)
    back = [sg for sg in segs if sg[2] < sg[1]]
    fwd = [sg for sg in segs if sg[2] > sg[1]]
    # against travel: 5 m of head pulleys (return speed) then the 490 m carry strand
    assert back[-1][2] == pytest.approx(500.0)
    assert back[-1][4] == pytest.approx(5 / 1000 + 490 / 500)
    # with travel: 5 m to the take-up, wrap, 500 m of return strand to the tail
    assert fwd[0][1:3] == (995.0, 1000.0)
    assert fwd[-1][1:3] == (0.0, 500.0)
    assert fwd[-1][4] == pytest.approx(505 / 1000)


def test_tail_drive_fronts_reach_the_head():
    segs = front_segments([500.0], 500.0, 990.0, 1000.0, C, 2.0, 10.0)
    ends = {sg[2] for sg in segs}
    assert 990.0 in ends  # with travel, up the carry strand
    up = [sg for sg in segs if sg[0] == "carry"]
    assert up[-1][4] == pytest.approx(2.0 + 490 / 500)
    down = [sg for sg in segs if sg[0] == "return"]
    assert down[0][1:3] == (500.0, 0.0)  # against travel, down the return strand and round
    assert down[-1][2] == pytest.approx(990.0)
    assert down[-1][4] == pytest.approx(2.0 + 510 / 1000)


def test_fronts_are_cut_at_the_top_of_the_plot():
    segs = front_segments([995.0], 500.0, 990.0, 1000.0, C, 0.0, 0.5)
    assert max(sg[4] for sg in segs) == pytest.approx(0.5)
    carry = [sg for sg in segs if sg[0] == "carry"][0]
    assert carry[2] == pytest.approx(990.0 - 500.0 * (0.5 - 0.005))


def test_no_speed_no_front():
    assert front_segments([995.0], 500.0, 990.0, 1000.0, {}, 0.0, 10.0) == []
