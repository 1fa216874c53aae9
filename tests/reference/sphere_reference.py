"""The third-party spherized R2C6 model as a yardstick for r2op's collision model.

Loads ``r2c6_minimal_spherized.urdf`` (211 collision spheres) with pinocchio, removes the
pairs its SRDF disables, and evaluates sphere–sphere penetration depths exactly (centre
distances), vectorised over configurations. Nothing of the reference is copied into r2op:
this module reads it from the shared folder at test time.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pinocchio as pin

FloatArray = npt.NDArray[np.float64]
REPO = Path(__file__).resolve().parents[2]
URDF = "r2c6_minimal_spherized.urdf"
SRDF = "r2c6.srdf"


def reference_folder() -> Path | None:
    """``$R2OP_SHARED/reference/r2c6`` or ``<repo>/../shared/reference/r2c6``, if present."""
    shared = Path(os.environ.get("R2OP_SHARED", REPO.parent / "shared"))
    folder = shared / "reference" / "r2c6"
    return folder if (folder / URDF).is_file() and (folder / SRDF).is_file() else None


class SphereReference:
    """The reference model's self-collision, sphere pair by sphere pair.

    Configurations are the 29 joint angles [rad] in r2op's joint order (the same as the
    reference model's). Self-collision does not depend on the base, so no base is given.
    """

    def __init__(self, folder: Path) -> None:
        urdf = str(folder / URDF)
        self.model = pin.buildModelFromUrdf(urdf)
        self.geom_model = pin.buildGeomFromUrdf(self.model, urdf, pin.GeometryType.COLLISION)
        self.data = self.model.createData()
        disabled = {
            frozenset((e.get("link1", ""), e.get("link2", "")))
            for e in ET.parse(folder / SRDF).getroot().iter("disable_collisions")
        }
        frames = self.model.frames
        self.sphere_link = [frames[g.parentFrame].name for g in self.geom_model.geometryObjects]
        self.joint_ids = sorted({int(g.parentJoint) for g in self.geom_model.geometryObjects})
        slot = {j: k for k, j in enumerate(self.joint_ids)}
        self.slot = np.array([slot[int(g.parentJoint)] for g in self.geom_model.geometryObjects])
        self.centre = np.array([g.placement.translation for g in self.geom_model.geometryObjects])
        self.radius = np.array([g.geometry.radius for g in self.geom_model.geometryObjects])
        first, second = [], []
        for i in range(len(self.sphere_link)):
            for j in range(i + 1, len(self.sphere_link)):
                a, b = self.sphere_link[i], self.sphere_link[j]
                if a != b and frozenset((a, b)) not in disabled:
                    first.append(i)
                    second.append(j)
        self.first = np.array(first)
        self.second = np.array(second)
        self.pair_links = [
            tuple(sorted((self.sphere_link[i], self.sphere_link[j])))
            for i, j in zip(first, second, strict=True)
        ]

    @property
    def link_pairs(self) -> list[tuple[str, str]]:
        """The enabled link pairs (sorted names), one per sphere pair."""
        return list(self.pair_links)

    def active(self, dropped: Iterable[tuple[str, str]] = ()) -> npt.NDArray[np.bool_]:
        """Mask of the sphere pairs checked when the link pairs ``dropped`` are left out."""
        drop = set(dropped)
        return np.array([p not in drop for p in self.pair_links], dtype=bool)

    def sphere_centres(self, joints: FloatArray) -> FloatArray:
        """World centres of every sphere, (B, 211, 3), for joint sets ``joints`` (B, 29)."""
        out = np.empty((len(joints), len(self.joint_ids), 4, 4))
        for k, q in enumerate(joints):
            pin.forwardKinematics(self.model, self.data, np.asarray(q, dtype=float))
            for s, j in enumerate(self.joint_ids):
                out[k, s] = self.data.oMi[j].homogeneous
        placements = out[:, self.slot]
        centres: FloatArray = (
            np.einsum("bnij,nj->bni", placements[..., :3, :3], self.centre) + placements[..., :3, 3]
        )
        return centres

    def depths(self, joints: FloatArray) -> FloatArray:
        """Penetration depth [m] of every enabled sphere pair, (B, P); ≤ 0 means apart."""
        c = self.sphere_centres(joints)
        gap = np.linalg.norm(c[:, self.first] - c[:, self.second], axis=-1)
        depth: FloatArray = self.radius[self.first] + self.radius[self.second] - gap
        return depth

    def max_depth(self, joints: FloatArray, dropped: Iterable[tuple[str, str]] = ()) -> FloatArray:
        """Deepest penetration [m] per configuration, (B,), leaving out link pairs ``dropped``."""
        depth = self.depths(joints)[:, self.active(dropped)]
        out: FloatArray = depth.max(axis=1)
        return out

    def link_pair_contact_counts(self, joints: FloatArray) -> dict[tuple[str, str], int]:
        """Per enabled link pair, how many of the configurations have it in contact."""
        touching = self.depths(joints) > 0.0
        counts: dict[tuple[str, str], int] = {}
        per_pair: dict[tuple[str, str], npt.NDArray[np.bool_]] = {}
        for k, pair in enumerate(self.pair_links):
            if pair in per_pair:
                per_pair[pair] |= touching[:, k]
            else:
                per_pair[pair] = touching[:, k].copy()
        for pair, hits in per_pair.items():
            counts[pair] = int(hits.sum())
        return counts

    def pinocchio_in_collision(self, joints: FloatArray) -> bool:
        """pinocchio/coal's own verdict over the enabled pairs (a cross-check)."""
        gm = self.geom_model.copy()
        gm.removeAllCollisionPairs()
        for k in range(len(self.first)):
            gm.addCollisionPair(pin.CollisionPair(int(self.first[k]), int(self.second[k])))
        gd = gm.createData()
        return bool(pin.computeCollisions(self.model, self.data, gm, gd, np.asarray(joints), True))
