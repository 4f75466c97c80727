"""The interpreter: runs checked IR on a backend, with tasks on the simulation clock, motion and monitors.

Execution model (docs/pages/execution.md):

* Every statement list runs in a *task*, a Python generator that yields when it must wait:
  for a motion to end, for simulated time (PAUSE), for an event (WAIT), for the fingers,
  or for the branches of a COBEGIN. The scheduler resumes every task that can go on, and when
  all are waiting it advances the world by one control tick: it commands every active
  motion's set-point, steps the backend, reads the sensors and evaluates every active monitor.
  On an exact backend (the kinematic one) ticks on which nothing is watched are skipped.
* A MOVE is planned completely before the arm moves (pre-flight): every point is solved by
  inverse kinematics, straight segments are checked along their whole length, and one
  jerk-limited trajectory through all points is built; any problem is a run-time error at the
  MOVE with the reason.
* A monitor whose condition becomes true fires once (it is then disabled until ENABLEd): its
  action runs as a new task at that tick. STOP brakes the arm within its limits and ends the
  MOVE; ABORT ends the program.

The package: ``core`` (the Executor, the context every part is given), ``scheduler`` (the
clock and the tasks), ``dispatch`` (the statement table), the handlers by concern
(``statements``, ``monitors``, ``move`` with ``planning``, ``motion``, ``hands``, ``compliance``), and
``evaluation``, ``limits``, ``arms``, ``operands``, ``state``, ``options`` beneath them.
"""

from robolang.runtime.executor.compliance import (
    CENTER_ADMITTANCE as CENTER_ADMITTANCE,
    CENTER_GAIN as CENTER_GAIN,
    CENTER_MAX_SPEED as CENTER_MAX_SPEED,
    CENTER_TIMEOUT as CENTER_TIMEOUT,
    CENTER_TOUCH as CENTER_TOUCH,
    FORCE_ADMITTANCE as FORCE_ADMITTANCE,
    FORCE_MAX_SPEED as FORCE_MAX_SPEED,
    TORQUE_ADMITTANCE as TORQUE_ADMITTANCE,
    TORQUE_MAX_SPEED as TORQUE_MAX_SPEED,
)
from robolang.runtime.executor.core import Executor as Executor
from robolang.runtime.executor.move import DEPROACH_DISTANCE as DEPROACH_DISTANCE
from robolang.runtime.executor.options import (
    RunEvent as RunEvent,
    RunOptions as RunOptions,
    RunResult as RunResult,
    StepResult as StepResult,
)
from robolang.runtime.executor.state import Value as Value

#: How deep the executor lets Python recurse for one long expression (the front end's limit too:
#: what checks, runs). A statement nested deeper is E717; 5900 frames fit the main thread's stack.
RECURSION_LIMIT = 6000
