"""The robot core: robot folders, kinematics (pinocchio), the kinematic graph, collisions (coal).

``r2op.robot.folder`` and ``r2op.robot.graph`` need only the standard library and pydantic;
``model``, ``kinematics`` and ``collision`` import pinocchio and coal.
"""
