"""A physical rope that executes plans, the floor above the plans: a discrete elastic
rod on MuJoCo's cable (:mod:`.rope`), hands that grasp it and move by the plan's unit
motions (:mod:`.motion`), each step checked by reading the rope's shape back as a
crossing state (:mod:`.shape`, :mod:`.run`), storyboards and movies (:mod:`.movie`),
and the paper's Fig. 10, a twisted rope making a loop (:mod:`.twist`).  Needs the
``sim`` extra (docs/simulation.md).
"""

#: the MuJoCo release the rope is written for: its ``<composite type="cable">`` with the
#: ``mujoco.elasticity.cable`` plugin (MuJoCo 4 rejects ``<composite>``)
MUJOCO_VERSION = "3.17.0"


def available() -> bool:
    """Whether the sim extra is installed."""
    try:
        import mujoco  # noqa: F401
    except ImportError:
        return False
    return True
