"""felis.Episode: stepping in pieces, and a push against the impulse-momentum law."""

import numpy as np
import pytest

import felis


def test_steps_in_pieces_equal_one_run(walk):
    scenario = felis.load(walk, overrides={"duration": 5.0, "output.plots": False})
    pieces = felis.Episode(scenario)
    assert pieces.step(1000) == 1000
    assert pieces.time == pytest.approx(1.0)
    assert pieces.step(4000) == 4000
    whole = felis.Episode(scenario)
    assert whole.step(5000) == 5000
    assert pieces.done and whole.done
    assert pieces.step(10) == 0  # the episode is over
    a, b = pieces.state(), whole.state()
    assert a.keys() == b.keys()
    for key in a:
        assert np.array_equal(np.asarray(a[key]), np.asarray(b[key])), key
    # And both are what felis.run computes.
    ran = felis.run(scenario)
    for result in (pieces.result(), whole.result()):
        assert result.summary == ran.summary
        for name, series in ran.timeseries.items():
            assert np.array_equal(result.timeseries[name], series), name


def test_state_names_the_joints_and_muscles(walk):
    episode = felis.Episode(walk, overrides={"duration": 0.1})
    episode.step(10)
    state = episode.state()
    assert state["joint_names"][0] == "LF_shoulder"
    assert len(state["joint_angle"]) == len(state["joint_velocity"]) == 12
    assert len(state["foot_force"]) == 4
    assert any(name.endswith("_act") for name in state["channels"])
    with pytest.raises(ValueError):
        episode.push("tail", [1.0, 0.0, 0.0], 0.01)


FLOATING = """name: floating
model: {model}
duration: 1.0
physics:
  gravity: 0.01
start:
  drop_height: 0.02
controller:
  type: posture
  kp: [8, 8, 0.5]
  kd: [0.3, 0.05, 0.001]
"""


def floating_cat(tmp_path, root):
    """The posture-held cat 2 cm above the ground in a very weak gravity field: it touches
    nothing for the whole test, so the push is the only external force that differs between the
    pushed and the unpushed twin (a uniform field accelerates both twins alike). The paw gains
    are softer than the posture defaults, which are unstable on a 9 g paw without ground contact
    at a 1 ms step."""
    path = tmp_path / "floating.yaml"
    path.write_text(FLOATING.format(model=root / "configs/models/cat.yaml"))
    return felis.Episode(path)


def test_push_changes_torso_velocity_by_impulse_over_mass(tmp_path, root):
    force, duration = 10.0, 0.05  # N upward on the torso for 50 ms: J = 0.5 N s
    pushed, still = floating_cat(tmp_path, root), floating_cat(tmp_path, root)
    for episode in (pushed, still):
        episode.step(100)
    pushed.push("torso", [0.0, 0.0, force], duration)
    # Well after the push (at 0.4 s): the posture PD has stopped the legs' motion relative to
    # the torso (joint velocities below 1e-4 rad/s by then).
    pushed.step(300)
    still.step(300)
    assert sum(pushed.state()["foot_force"]) == 0.0  # still in the air
    mass = still.result().summary["mass"]
    delta = pushed.state()["torso_velocity"] - still.state()["torso_velocity"]
    expected = force * duration / mass
    # Momentum: the whole animal gains J = F t, so its centre of mass gains J / M exactly; with
    # the joints held still the torso moves with it, up to the slow pitch the push starts (the
    # torso's centre of mass is not exactly above the animal's): about 0.1 % here, so 1 %.
    assert delta[2] == pytest.approx(expected, rel=0.01)
    assert abs(delta[0]) < 0.01 * expected
    assert abs(delta[1]) < 1e-12  # the model is left-right symmetric
