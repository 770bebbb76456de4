"""The GIL is released while crass works: Python threads run alongside a fill, two
fills in two threads run side by side, and on an idle machine with two cores they take
less wall time than one after the other."""

import os
import threading
import time

import pytest

import crass


@pytest.fixture(scope="module")
def cloud(scan):
    return crass.read_cloud(scan)


def fill_a_few(cloud, times=3):
    for _ in range(times):
        crass.fill(cloud.points, cloud.normals, threads=1)


def test_python_runs_while_a_fill_runs(cloud):
    start = time.perf_counter()
    fill_a_few(cloud, 1)
    alone = time.perf_counter() - start

    worker = threading.Thread(target=fill_a_few, args=(cloud, 1))
    longest_gap, last = 0.0, time.perf_counter()
    worker.start()
    while worker.is_alive():
        now = time.perf_counter()
        longest_gap, last = max(longest_gap, now - last), now
    worker.join()
    # Held for the whole call, the GIL would stop this loop for about `alone`.
    assert longest_gap < 0.25 * alone, f"the main thread stalled {longest_gap:.3f} s of a {alone:.3f} s fill"


def test_two_fills_run_side_by_side(cloud):
    """Two threads start a fill each. With the GIL held through the call the second
    fill could only run once the first returned, so the two would end a whole fill
    apart; released, they share the cores and end close together."""
    intervals = []

    def timed():
        start = time.perf_counter()
        fill_a_few(cloud, 1)
        intervals.append((start, time.perf_counter()))

    threads = [threading.Thread(target=timed) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (a0, a1), (b0, b1) = intervals
    mean = ((a1 - a0) + (b1 - b0)) / 2
    assert abs(a1 - b1) < 0.4 * mean, f"the fills ended {abs(a1 - b1):.3f} s apart ({intervals})"


def busy() -> bool:
    """Other processes hold the cores (a load average above 1.5 per core): two threads
    cannot get two cores, whatever the GIL does."""
    return os.getloadavg()[0] > 1.5 * (os.cpu_count() or 1)


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs two cores")
def test_two_threads_fill_faster_than_in_turn(cloud):
    if busy():
        pytest.skip(f"the machine is busy (load average {os.getloadavg()[0]:.1f}); the side-by-side test stands")
    fill_a_few(cloud, 1)  # warm up
    ratios = []
    for _ in range(3):  # a busy machine can spoil one attempt
        start = time.perf_counter()
        fill_a_few(cloud)
        fill_a_few(cloud)
        in_turn = time.perf_counter() - start

        threads = [threading.Thread(target=fill_a_few, args=(cloud,)) for _ in range(2)]
        start = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        together = time.perf_counter() - start
        ratios.append(together / in_turn)
        if ratios[-1] < 0.8:
            break
    assert min(ratios) < 0.8, f"two threads took {ratios} of the time in turn"
