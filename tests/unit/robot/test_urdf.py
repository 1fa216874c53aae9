"""Reading a URDF's kinematic tree: its own links and joints only."""

from __future__ import annotations

from pathlib import Path

from r2op.robot.urdf import read_urdf

URDF = """<robot name="two">
  <link name="base"/>
  <link name="arm"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <transmission name="shoulder_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="shoulder_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <gazebo reference="arm"><material>Gazebo/Grey</material></gazebo>
</robot>
"""


def test_a_transmission_s_joint_is_not_a_second_joint(tmp_path: Path) -> None:
    """Transmissions name joints too (Talos's URDF has one for every joint): only the
    robot's own <joint> elements make the tree."""
    path = tmp_path / "two.urdf"
    path.write_text(URDF)
    tree = read_urdf(path)
    assert [j.name for j in tree.joints] == ["shoulder"]
    assert tree.root == "base"
