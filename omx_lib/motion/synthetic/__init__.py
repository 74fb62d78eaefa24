"""SYNTHETIC human motion library: deterministic, procedurally generated LAFAN1-skeleton BVH clips.

Nothing here is motion capture. Every clip is computed from smooth functions of time (sinusoids,
smoothstep and minimum-jerk blends, shape-preserving cubic keyframes, ballistic flights) on a skeleton
with LAFAN1's joint names and hierarchy and adult proportions (BVH, Y-up, centimetres, 30 frames/s,
facing +Z, left side at +X). It is the pipeline's default input because no real mocap can be
downloaded; the pipeline stores the clips under data/raw/synthetic/ so they are never taken for mocap.

Catalogue: the standard set (everyday motions), the extreme set (flights, spins, rolls, fast kicks)
and `unseen_NN`, seeded random variants of the standard set for generalization tests.

Two constructions keep the body consistent with the ground:
- foot-driven motions (walk ... kick): the pelvis path and the world-frame foot placements are
  designed and the legs come from analytic two-bone IK, so stance feet neither slide nor float;
- contact-resolved motions (cartwheel, forward_roll, kip_up): every joint angle, the root's
  included, is keyframed; on each frame the lowest contact sphere of the body (feet, hands, back,
  head ...) is put on the ground and rolls there without slipping, which moves the root.
In flight (designed for jogging and jumps; emergent for the kip-up, which takes off where its support
would have to pull it down faster than gravity) the centre of mass follows a parabola under g = 9.81 m/s^2.

Modules, in dependency order: `body`, `curves`, `rotations`, `design`, `locomotion` (foot-driven motions),
`standard`, `jumps` (jumps and kicks), `acrobatics` (ground acrobatics), `catalogue` (names, `generate`).
"""

from omx_lib.motion.synthetic.body import EXTREME, FPS, STANDARD
from omx_lib.motion.synthetic.catalogue import generate, library

__all__ = ["EXTREME", "FPS", "STANDARD", "generate", "library"]
