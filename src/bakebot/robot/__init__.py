"""The robot: the interface the executor drives, a simulated kitchen robot, fault injection."""

from bakebot.robot.faults import FaultInjector, FaultProfile, FaultSpec, load_fault_profile
from bakebot.robot.interface import Atom, DetectedObject, Detection, Disturbable, Outcome, Robot, Status
from bakebot.robot.sim import SimulatedRobot, load_durations
from bakebot.robot.world import Durations, World

__all__ = [
    "Atom",
    "DetectedObject",
    "Detection",
    "Disturbable",
    "Durations",
    "FaultInjector",
    "FaultProfile",
    "FaultSpec",
    "Outcome",
    "Robot",
    "SimulatedRobot",
    "Status",
    "World",
    "load_durations",
    "load_fault_profile",
]
