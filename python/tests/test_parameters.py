"""Parameters from a file, a dict or None, checked by the runtime's own reader: the same messages, as ValueError."""
import pytest

import bipedgen


def test_the_bundled_robot_file_and_its_dict_are_the_same_parameters(robot_file, robot_dict):
    from_file = bipedgen.load_parameters(robot_file)
    assert from_file.values == bipedgen.load_parameters(robot_dict).values == bipedgen.load_parameters().values
    assert sorted(from_file.values) == sorted(bipedgen.parameter_names)
    assert from_file.file == str(robot_file)


def test_every_digit_of_a_dict_value_reaches_the_reader(robot_dict):
    odd = dict(robot_dict, m3=12.000000000000002)  # one ulp above 12
    assert bipedgen.load_parameters(odd)["m3"] == 12.000000000000002


@pytest.mark.parametrize(
    "change, words",
    [
        ({"m3": -12.0}, ["parameters dict", "'m3'", "positive"]),
        ({"l2": "long"}, ["'l2'", "number"]),
        ({"mass": 3.0}, ["'mass'", "unknown"]),
        ({"b1": 0.5}, ["'b1'", "b1 <= l1 does not hold"]),
        ({"beta": 2.0}, ["'beta'", "angle"]),
    ],
)
def test_a_bad_dict_raises_value_error_naming_the_key(robot_dict, change, words):
    with pytest.raises(ValueError) as error:
        bipedgen.load_parameters(dict(robot_dict, **change))
    for word in words:
        assert word in str(error.value)


def test_a_missing_key_is_named(robot_dict):
    incomplete = {k: v for k, v in robot_dict.items() if k != "I3"}
    with pytest.raises(ValueError, match="'I3'.*missing"):
        bipedgen.load_parameters(incomplete)


def test_a_bad_file_is_named_with_its_line(tmp_path, robot_file):
    bad = tmp_path / "robot.yaml"
    bad.write_text(robot_file.read_text().replace("m3: 12.0", "m3: -1"))
    with pytest.raises(ValueError, match=r"robot\.yaml:\d+: key 'm3'.*positive"):
        bipedgen.models.full_ss.constants(bad)
    with pytest.raises(ValueError, match="absent.yaml: cannot open"):
        bipedgen.load_parameters(tmp_path / "absent.yaml")


def test_other_types_are_type_errors():
    with pytest.raises(TypeError, match="params"):
        bipedgen.load_parameters(3.0)
