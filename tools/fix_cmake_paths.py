"""
Rewrite the build-machine include paths baked into the Jazzy wheels' CMake exports.

The exported targets of the message packages name
/opt/python/cp311-cp311/include/python3.11 and the numpy include directory of
the machine that built the wheels; CMake refuses to generate with paths that do
not exist.  This replaces them, in every share/**/*.cmake of the venv, with the
local Python include directory and the venv's numpy include directory.
Idempotent: a second run finds nothing to replace.
"""

import pathlib
import sys
import sysconfig

import numpy

BUILD_NUMPY = '/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include'
BUILD_PYTHON = '/opt/python/cp311-cp311/include/python3.11'


def main():
    prefix = pathlib.Path(sys.prefix)
    replacements = (
        (BUILD_NUMPY, numpy.get_include()),
        (BUILD_PYTHON, sysconfig.get_paths()['include']),
    )
    changed = 0
    for path in (prefix / 'share').rglob('*.cmake'):
        text = path.read_text()
        new = text
        for old, local in replacements:
            new = new.replace(old, local)
        if new != text:
            path.write_text(new)
            changed += 1
    print(f'fix_cmake_paths: rewrote {changed} CMake file(s) under {prefix}/share')


if __name__ == '__main__':
    main()
