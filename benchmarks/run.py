"""Speed measurements, printed as a table: `make bench`. Never asserted.

Every ``benchmarks/bench_*.py`` module defines ``cases()``, yielding
``(name, function, note)``: ``function`` takes no argument; ``note`` says what the
number should be compared with (a budget, or the case it is a ratio against). Each
function is called once to warm up, then timed as the best of several repeats.
"""

import importlib.util
import pathlib
import sys
import time

HERE = pathlib.Path(__file__).parent


def best_time(function, repeat=7, min_seconds=0.2):
    function()
    best = float("inf")
    for _ in range(repeat):
        calls, start = 0, time.perf_counter()
        while True:
            function()
            calls += 1
            elapsed = time.perf_counter() - start
            if elapsed >= min_seconds / repeat or calls >= 1000:
                break
        best = min(best, elapsed / calls)
    return best


def main(pattern="bench_*.py"):
    rows = []
    for path in sorted(HERE.glob(pattern)):
        spec = importlib.util.spec_from_file_location(path.stem, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        for name, function, note in module.cases():
            seconds = best_time(function)
            rows.append((path.stem.removeprefix("bench_"), name, seconds, note))
            print(f"{rows[-1][0]:<10} {name:<55} {seconds * 1e3:>10.2f} ms   {note}", flush=True)
    return rows


if __name__ == "__main__":
    print(f"{'module':<10} {'case':<55} {'time':>13}   note")
    main(*sys.argv[1:])
