"""r2op: declarative constrained operations for Robonaut 2.

The public API grows stage by stage (load, validate, compile, plan, run); the robot core is
in :mod:`r2op.robot`.
"""

__version__ = "0.1.0"
__all__ = ["__version__"]
