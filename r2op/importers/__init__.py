"""Importers: other tools' files turned into r2op operations.

:mod:`r2op.importers.robowflex` translates a MoveIt MotionPlanRequest written in robowflex's
YAML (``r2op import robowflex``). It reads the file field by field
(:mod:`~r2op.importers.fields`), places r2op's root link under the frame MoveIt's virtual
joint moves (:mod:`~r2op.importers.anchor`), turns MoveIt's constraints into r2op's
(:mod:`~r2op.importers.bounds`) and writes the operation (:mod:`~r2op.importers.emit`); its
diagnostics carry the codes of :mod:`r2op.codes` (``M``).
"""
