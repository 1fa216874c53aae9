"""``r2op view``: a 3D browser view of operations, plans and run logs (built on viser).

The scene graph is plain data, built without viser's server (so it is unit-tested; its
rotations are :mod:`viser.transforms`):
:mod:`~r2op.view.model` (what is drawn), :mod:`~r2op.view.shapes` (bodies from
``foxglove.SceneEntity`` messages), :mod:`~r2op.view.poses` (every frame's pose at every
sample), :mod:`~r2op.view.volumes` (constraint volumes and ACM changes),
:mod:`~r2op.view.notes` (diagnostics linked to frames) and :mod:`~r2op.view.meshes`. It
is built from an operation or a plan file (:mod:`~r2op.view.operation`) or from a run log
(:mod:`~r2op.view.log`);
:mod:`~r2op.view.inputs` tells them apart. ``--watch`` is :mod:`~r2op.view.watch` (noticing
saves), :mod:`~r2op.view.session` (validate, compile, plan, draw again) and
:mod:`~r2op.view.planning` (re-planning only what changed). :mod:`~r2op.view.server` is the
viser server and its panel; :mod:`~r2op.view.screenshot` takes headless Chromium pictures
of it.
"""
