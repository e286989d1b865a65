"""
package.xml declares every import, so rosdep installs what a real Jazzy install needs.

Every top-level module imported by the package (and its launch file) must be an
exec_depend, and every one the tests import a test_depend or exec_depend, by its
rosdep key. The license file matches package.xml.
"""

import ast
from pathlib import Path
import sys
import xml.etree.ElementTree as ET

PKG = Path(__file__).resolve().parents[1]
MANIFEST = ET.parse(PKG / 'package.xml').getroot()
# rosdep keys of the Python modules that are not ROS packages of the same name
KEYS = {'numpy': 'python3-numpy', 'yaml': 'python3-yaml', 'pytest': 'python3-pytest',
        'hypothesis': 'python3-hypothesis', 'rosbags': 'python3-rosbags-pip',
        'scipy': 'python3-scipy'}
# the package and the repository's own modules (test/: ros_harness, helpers, ...; bench/)
OURS = {'orientation_node'} | {p.stem for d in (PKG / 'test', PKG.parent / 'bench')
                               for p in d.glob('*.py')}


def _imports(paths):
    names = set()
    for path in paths:
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                names.update(a.name.split('.')[0] for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                names.add(node.module.split('.')[0])
    return {n for n in names if n not in sys.stdlib_module_names and n not in OURS}


def _declared(*tags):
    return {e.text for tag in tags for e in MANIFEST.iter(tag)}


def test_every_runtime_import_is_an_exec_depend():
    code = list((PKG / 'orientation_node').rglob('*.py')) + list((PKG / 'launch').glob('*.py'))
    missing = {KEYS.get(n, n) for n in _imports(code)} - _declared('exec_depend', 'depend')
    assert not missing, missing


def test_every_test_import_is_declared():
    tests = list((PKG / 'test').glob('*.py'))
    declared = _declared('exec_depend', 'depend', 'test_depend')
    missing = {KEYS.get(n, n) for n in _imports(tests)} - declared
    assert not missing, missing


def test_each_dependency_is_declared_once():
    tags = ('depend', 'exec_depend', 'build_depend', 'test_depend')
    entries = [(e.tag, e.text) for tag in tags for e in MANIFEST.iter(tag)]
    assert len(entries) == len(set(entries)), sorted(
        {e for e in entries if entries.count(e) > 1})


def test_license_matches_the_manifest():
    assert MANIFEST.find('license').text == 'Apache-2.0'
    text = (PKG / 'LICENSE').read_text()
    assert 'Apache License' in text and 'Version 2.0, January 2004' in text
    assert (PKG.parent / 'orientation_interfaces' / 'LICENSE').read_text() == text
    assert {u.get('type') for u in MANIFEST.iter('url')} >= {'website', 'repository'}


def test_no_runtime_import_of_a_private_module():
    """The package uses the dependencies' public API only (no ``rclpy.impl``, ``_rclpy...``)."""
    code = list((PKG / 'orientation_node').rglob('*.py')) + list((PKG / 'launch').glob('*.py'))
    private = []
    for path in code:
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                modules = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                modules = [node.module]
            else:
                continue
            private += [f'{path.name}: {m}' for m in modules if m.split('.')[0] not in OURS
                        and any(p.startswith('_') or p == 'impl' for p in m.split('.'))]
    assert not private, private
