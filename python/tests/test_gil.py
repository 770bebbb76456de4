"""The GIL is released while crass works.

Three properties, from the strictest to the one the issue names:

1. A Python thread keeps running while another thread is inside crass.fill: it ticks
   through the middle of the call, where a held GIL would stop it. This holds on any
   machine, however loaded: it needs the counting thread to get some CPU, not a core.
2. Two fills started together end together; with the GIL held through the call the
   second could only run once the first returned, a whole fill later.
3. Two threads fill in less wall time than in turn. Whether a second core is there to
   run the second thread is the machine's choice: with other sessions compiling on
   the two cores (Linux schedules each session as one group), two threads of a process
   get about the CPU of one, whatever the GIL does. So the same comparison is made,
   interleaved, for two `crass fill` processes on the same scan, which share no GIL:
   the threads must gain as much wall time as the processes: the median over five
   pairs of runs of (threads' ratio together / in turn) - (processes' ratio) stays
   under 0.25. On an idle two-core machine that means about half the time in turn;
   on one whose cores others hold, the processes show what was to be had, and
   property 1 still tells a released GIL from a held one.
"""

import os
import statistics
import subprocess
import threading
import time

import pytest
from conftest import make_scan

import crass

THREADS = 1  # one thread inside each fill, so two fills want exactly two cores


@pytest.fixture(scope="module")
def big_scan(crass_binary, tmp_path_factory):
    """A 100,000-point torso with four cavities: about half a second of one core per
    fill, long against thread start-up and the scheduler's time slices."""
    return make_scan(crass_binary, tmp_path_factory.mktemp("gil"), "big", 100000, 7)


@pytest.fixture(scope="module")
def cloud(big_scan):
    loaded = crass.read_cloud(big_scan)
    crass.fill(loaded.points, loaded.normals, threads=THREADS)  # warm up: pages, allocator
    return loaded


def fill(cloud):
    crass.fill(cloud.points, cloud.normals, threads=THREADS)


def test_python_runs_in_the_middle_of_a_fill(cloud):
    ticks, done = [], threading.Event()

    def count():
        n = 0
        while not done.is_set():
            n += 1
            if n % 500 == 0:
                ticks.append(time.perf_counter())

    window = []

    def timed_fill():
        start = time.perf_counter()
        fill(cloud)
        window.extend((start, time.perf_counter()))
        done.set()

    counter, worker = threading.Thread(target=count), threading.Thread(target=timed_fill)
    counter.start()
    worker.start()
    worker.join()
    counter.join()
    start, end = window
    quarter = (end - start) / 4
    # The first and last quarters hold the Python parts of crass.fill (arguments,
    # configuration, the report's json.loads), where the GIL changes hands anyway; the
    # middle half is inside the C++ call.
    second = sum(start + quarter <= t < start + 2 * quarter for t in ticks)
    third = sum(start + 2 * quarter <= t < end - quarter for t in ticks)
    assert second > 0 and third > 0, (f"no Python ran in the middle of a {end - start:.3f} s fill: {second} and "
                                      f"{third} ticks in its second and third quarters, {len(ticks)} in all")


def test_two_fills_end_together(cloud):
    """With the GIL held through the call the two would end a whole fill apart."""
    intervals = []

    def timed():
        start = time.perf_counter()
        fill(cloud)
        intervals.append((start, time.perf_counter()))

    threads = [threading.Thread(target=timed) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (a0, a1), (b0, b1) = intervals
    mean = ((a1 - a0) + (b1 - b0)) / 2
    assert abs(a1 - b1) < 0.4 * mean, f"the fills ended {abs(a1 - b1):.3f} s apart ({intervals})"


def in_turn_and_together(one):
    """Wall seconds of one() twice in turn, then of two one() in two threads."""
    start = time.perf_counter()
    one()
    one()
    in_turn = time.perf_counter() - start
    threads = [threading.Thread(target=one) for _ in range(2)]
    start = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return in_turn, time.perf_counter() - start


def test_two_threads_fill_in_less_wall_time_than_in_turn_as_processes_do(crass_binary, big_scan, cloud, tmp_path):
    outputs = iter(range(1000))

    def process():
        subprocess.run([crass_binary, "fill", big_scan, "-o", tmp_path / f"o{next(outputs)}.ply", "--quiet",
                        "--threads", str(THREADS)], check=True, capture_output=True)

    process()  # warm up: the binary and the scan in the page cache
    threads, processes = [], []
    for repeat in range(5):  # pairs, the order alternating, so a change of load falls on both
        for kind in ((threads, processes) if repeat % 2 else (processes, threads)):
            in_turn, together = in_turn_and_together((lambda: fill(cloud)) if kind is threads else process)
            kind.append(together / in_turn)
    gap = statistics.median(t - p for t, p in zip(threads, processes))
    message = (f"two threads took {statistics.median(threads):.2f} of the wall time in turn, two processes "
               f"{statistics.median(processes):.2f} (ratios of the 5 pairs: threads {[round(r, 2) for r in threads]}, "
               f"processes {[round(r, 2) for r in processes]}; {len(os.sched_getaffinity(0))} cores, load average "
               f"{os.getloadavg()[0]:.1f})")
    print(message)  # shown by pytest -rA
    # Held through the call, the GIL would keep the threads at about 1 while the
    # processes gain: on an idle two-core machine about 1 against 0.5 + 0.25. The
    # processes also overlap their reading and writing, so under load they gain a
    # little more than the threads (medians 1.00 against 0.79 at load 8.6).
    assert gap < 0.25, message
