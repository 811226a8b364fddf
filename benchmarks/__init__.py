"""The benchmark scripts (``python benchmarks/<name>.py``; each prints a table and saves it under
``benchmarks/results/``) as a package, so tests import them (``from benchmarks import transfer``) and they import
each other (``from benchmarks.table import save_table``) without editing ``sys.path``. ``reference_model`` is the
independent RK4 integration of the model the fidelity benchmark and ``tests/test_fidelity.py`` compare with."""
