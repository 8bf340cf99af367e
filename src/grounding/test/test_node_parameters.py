# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The wac node's WAC options: declared, passed to the grounder, bad values refused."""

import os

from grounding.node import WacNode
import pytest
import rclpy
from rclpy.parameter import Parameter

DOMAIN_ID = int(os.environ.get('GROUNDING_TEST_DOMAIN_ID', '171'))


@pytest.fixture
def node_with():
    """Return a function that starts the wac node with parameters (name:=value strings)."""
    nodes = []

    def start(*parameters):
        rclpy.init(args=['--ros-args'] + [a for p in parameters for a in ('-p', p)],
                   domain_id=DOMAIN_ID)
        nodes.append(WacNode())
        return nodes[-1]
    yield start
    for node in nodes:
        node.destroy_node()
    rclpy.try_shutdown()


def test_the_defaults_are_the_papers(node_with):
    p = node_with().grounder.parameters
    assert (p.scale_features, p.select_C, p.negatives, p.confidence, p.calibration) == (
        False, 'fixed', 'rings', 'max', 'sigmoid')
    assert tuple(p.C_grid) == (0.001, 0.01, 0.1, 1.0, 10.0, 100.0) and p.cv_folds == 5


def test_options_given_at_start_reach_the_grounder(node_with):
    node = node_with('scale_features:=true', 'select_C:=cv', 'C_grid:=[0.1, 1.0]',
                     'negatives:=mix', 'confidence:=calibrated', 'calibration:=isotonic',
                     'cv_folds:=3')
    p = node.grounder.parameters
    assert (p.scale_features, p.select_C, p.negatives, p.confidence, p.calibration) == (
        True, 'cv', 'mix', 'calibrated', 'isotonic')
    assert tuple(p.C_grid) == (0.1, 1.0) and p.cv_folds == 3


@pytest.mark.parametrize('parameter,reason', [
    ('negatives:=near', "parameter 'negatives': negatives must be one of 'rings', 'all', "
                        "'mix'; got 'near'"),
    ('confidence:=softmax', "parameter 'confidence'"),
    ('C_grid:=[-1.0]', "parameter 'C_grid': C_grid must hold at least one finite C > 0"),
])
def test_a_bad_option_at_start_is_refused_naming_it(node_with, parameter, reason):
    with pytest.raises(ValueError) as error:
        node_with(parameter)
    assert reason in str(error.value)


def test_ros2_param_set_validates_the_options(node_with):
    node = node_with()
    ok = node.set_parameters([Parameter('negatives', value='all'),
                              Parameter('confidence', value='normalised')])
    assert all(r.successful for r in ok)
    assert node.grounder.parameters.negatives == 'all'
    assert node.grounder.parameters.confidence == 'normalised'
    for parameter, reason in ((Parameter('select_C', value='grid'), "parameter 'select_C'"),
                              (Parameter('calibration', value='beta'), "'calibration'"),
                              (Parameter('C_grid', value=[0.0]), "parameter 'C_grid'"),
                              (Parameter('cv_folds', value=1), '')):
        result = node.set_parameters([parameter])[0]
        assert not result.successful and reason in result.reason
    assert node.grounder.parameters.negatives == 'all'          # nothing changed
    assert node.grounder.parameters.select_C == 'fixed'
