"""`run_node`: the one main() of every node (start, spin, stop on SIGINT/SIGTERM, clean destroy, exit code)."""
from __future__ import annotations

import gc
import traceback
from typing import Callable, Optional, Sequence, TypeVar

import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from cpg_core.errors import CpgConfigError

from .stop import STOP
from .tick_thread import SerializedExecutor, TickThread

N = TypeVar("N", bound=Node)

# Longest a stop request waits for the executor: a no-op steady timer wakes the wait this often, so the Python
# signal handler runs (it cannot while rcl_wait blocks) and the loop sees the flag. spin_once() without a timeout
# keeps the executor's wait generator (with a timeout it builds a new one, and a timeout timer, every wait).
WAKE_PERIOD_S = 0.05


def run_node(name: str, factory: Callable[[], N], *, args: Optional[Sequence[str]] = None,
             start: Optional[Callable[[N], None]] = None,
             startup_errors: tuple[type[BaseException], ...] = ()) -> int:
    """Build the node, spin it until a stop signal or a context shutdown, destroy it; return the exit code.

    Exit codes: 0 after a requested stop; 2 for a configuration error (CpgConfigError while building: the
    message is logged, no traceback); 1 for one of `startup_errors` while building ("cannot start") or when the
    node set ``node.failed`` (an exception its own thread reported). `start(node)` runs inside the try whose
    finally destroys the node, after the executor exists: a failure after a hardware link started still
    reaches destroy_node. A node's ``tick_thread`` (cpg_node_kit.tick_thread, or None) is started after that,
    runs its ticks under the lock every callback takes, and is stopped before destroy_node; a tick that raises
    is logged and exits 1. Anything else propagates (a bug).
    """
    if STOP.requested:              # a signal during the imports: nothing has been started
        return 0
    # No rclpy signal handler: the context stays valid while destroy_node runs and its last log lines go out.
    rclpy.init(args=list(args) if args is not None else None, signal_handler_options=SignalHandlerOptions.NO)
    logger = rclpy.logging.get_logger(name)
    node: Optional[N] = None
    ticker: Optional[TickThread] = None
    code = 0
    try:
        try:
            node = factory()
        except CpgConfigError as exc:
            logger.error(f"configuration error: {exc}")
            return 2
        except startup_errors as exc:
            if STOP.requested:
                return 0
            logger.error(f"cannot start {name}: {exc}")
            return 1
        # a node with a control loop of its own (cpg_node_kit.tick_thread): callbacks share its lock
        ticker = getattr(node, "tick_thread", None)
        executor = SingleThreadedExecutor() if ticker is None else SerializedExecutor(ticker.lock)
        executor.add_node(node)
        node.create_timer(WAKE_PERIOD_S, lambda: None, clock=Clock(clock_type=ClockType.STEADY_TIME))
        # The start-up objects (modules, configuration, the node) live as long as the process: out of the
        # collector's way, whose full passes over them cost ~20 ms on a 2-core VM (20 periods of a 1 kHz loop).
        gc.collect()
        gc.freeze()
        if start is not None and not STOP.requested:
            start(node)
        if ticker is not None and not STOP.requested:
            ticker.on_error = lambda exc: _tick_failed(node, logger, exc)
            ticker.start()
        while not STOP.requested and rclpy.ok():
            executor.spin_once()
    except ExternalShutdownException:
        pass
    except Exception:
        if not STOP.requested and rclpy.ok():
            raise
    finally:
        if node is not None:
            if ticker is not None:
                ticker.stop()              # no tick on a destroyed node
            node.destroy_node()
            if getattr(node, "failed", None) is not None:
                code = 1
        rclpy.try_shutdown()
        STOP.finished()
    return code


def _tick_failed(node: Node, logger, exc: BaseException) -> None:
    """A node's tick raised (a bug): log it with its traceback, mark the node failed (exit 1) and end the spin."""
    node.failed = exc   # type: ignore[attr-defined]
    logger.error("control loop failed: " + "".join(traceback.format_exception(exc)))
    rclpy.try_shutdown()
