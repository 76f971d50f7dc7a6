"""Helpers shared by the benchmark modules (benchmarks/ is on sys.path when run.py runs)."""


def alternating(explorer, **moves):
    """A zero-argument function: explorer.compute(**values) with one control flipped
    between two values on each call, so every call is a real change."""
    values = explorer.values()
    (name, (first, second)), = moves.items()
    flip = [first, second]

    def run():
        flip.reverse()
        values[name] = flip[0]
        return explorer.compute(**values)

    return run


def best_of(function, repeat=5):
    """The shortest of ``repeat`` timed calls after one warm-up call, s (for ratios
    that a benchmark prints in its notes)."""
    import time

    function()
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best
