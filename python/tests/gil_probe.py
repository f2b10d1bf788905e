"""Whether a native call lets other Python threads run: the call on a worker thread, timed right around
it, while the calling thread ticks; with the GIL held through the call no tick falls inside it."""
import threading
import time

import numpy as np


def longest_pause(call):
    """Runs call() on a worker thread while this thread ticks (a 1 ms sleep between ticks lets go of the
    GIL). Returns the call's duration and the longest stretch of it without a tick (s)."""
    span = {}

    def work():
        span["t0"] = time.monotonic()
        try:
            call()
        except Exception as e:  # raised again on the calling thread
            span["error"] = e
        span["t1"] = time.monotonic()

    ticks = []
    worker = threading.Thread(target=work)
    worker.start()
    while worker.is_alive():
        ticks.append(time.monotonic())
        time.sleep(0.001)
    worker.join()
    if "error" in span:
        raise span["error"]
    t0, t1 = span["t0"], span["t1"]
    inside = [t0] + [t for t in ticks if t0 < t < t1] + [t1]
    return t1 - t0, float(np.max(np.diff(inside)))
