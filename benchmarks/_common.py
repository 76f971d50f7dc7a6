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
