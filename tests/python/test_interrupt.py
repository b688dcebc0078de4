"""The GIL is released while solving, solves from several threads take turns, and Ctrl-C
interrupts a solve cleanly."""
import os
import signal
import threading
import time

import pytest

import coopt


def test_ctrl_c_raises_keyboard_interrupt_at_the_next_iteration(tmp_path):
    # A real SIGINT, as Ctrl-C sends, a second into a solve of about 3 s (99 iterations).
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt) as raised:
        coopt.solve("bat_perch", knots=321).save(tmp_path)
    timer.join()
    assert not os.listdir(tmp_path)  # nothing written
    # Stopped at an iteration, not run to the end and interrupted afterwards.
    last = raised.value.result
    assert last is not None and last.status == "Interrupted" and not last.good
    assert 0 < last.iterations < 99
    assert coopt.solve("mass_rail").good  # and the next solve runs as usual


def test_other_threads_run_while_solving():
    ticks = []
    running = threading.Event()
    running.set()

    def count():
        while running.is_set():
            ticks.append(1)
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    before = len(ticks)
    coopt.solve("bat_perch")
    during = len(ticks) - before
    running.clear()
    counter.join()
    assert during > 10  # held, the GIL would let it tick once at most


def test_solves_from_two_threads_take_turns_and_agree():
    alone = coopt.solve("brachistochrone").document
    results = [None, None]

    def solve(i):
        results[i] = coopt.solve("brachistochrone")

    threads = [threading.Thread(target=solve, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert r is not None and r.good
        assert {k: v for k, v in r.document.items() if k != "timing"} == \
            {k: v for k, v in alone.items() if k != "timing"}
