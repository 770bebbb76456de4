"""python -m crass.batch CONFIG INPUTS... --output-dir DIR [--scheduler ADDRESS|local]

Fills a batch of scans on Dask distributed (`crass-dask --help`; docs/batch.md).
As a module attribute, crass.batch stays the function crass.batch(...): importing
this module does not change what `crass.batch(config, inputs, output_dir)` calls.
"""

import sys
import types

from ._batch import batch as _batch
from ._batch import main


class _CallableModule(types.ModuleType):
    """`import crass.batch` binds this module to crass.batch; calling it runs the
    function, so crass.batch(...) works either way."""

    def __call__(self, *args, **kwargs):
        return _batch(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule

if __name__ == "__main__":
    sys.exit(main())
