"""
Start-up rules of the node: why a start cannot go on, in the user's terms.

Every start that cannot go on ends with one line, ``[orientation_node] cannot start:
<reason>``, on stderr and exit code 1 (``node.main``); the reasons are made here, from
the environment and the command line, with no ROS (tested without DDS in
test_startup.py). rcl decides what it accepts; these functions only put its refusal in
words that name what the user gave: the ``-p`` rule, the ``--params-file``, the
keystore.

Security is decided once, as rcl decides it, by :func:`decide_security`, which the node
and every command-line tool call before ``rclpy.init``: DDS security is on exactly when
``ROS_SECURITY_ENABLE`` is ``true`` (:func:`security_enabled`). A value plausibly
meant as on (``True``, ``1``, ``yes``, ...) is refused, since rcl would run the process
unsecured; with security on it runs secured or not at all (rcl is started with
``ROS_SECURITY_STRATEGY=Enforce``, because ``Permissive`` would run it unsecured when
the keystore or its enclave is missing).
"""

import ast
import contextlib
import os
import re
import shlex
import sys
import tempfile

import yaml

from orientation_node.rules.parameters import ros_arguments
from orientation_node.rules.words import with_closest

__all__ = ['StartupError', 'PREFIX', 'decide_security', 'security_enabled', 'fail_closed',
           'security_failure', 'tool_failure', 'init_failure', 'environment_failure',
           'rcl_text', 'unknown_parameters', 'held_stderr', 'check_domain', 'MAX_DDS_DOMAIN_ID']

#: What every start-up failure line starts with.
PREFIX = '[orientation_node] cannot start: '
#: Values of ROS_SECURITY_ENABLE a user plausibly meant as on (compared in lower case).
_MEANT_ON = ('true', '1', 'yes', 'on', 'y', 'enable', 'enabled')


#: The highest ROS_DOMAIN_ID a DDS middleware can use: DDS maps domain d to the UDP ports
#: 7400 + 250 d + ..., which must stay below 65 536 (the ROS 2 documentation's "Domain ID"
#: page). Fast DDS ends the process with its own error above it, before rclpy can report.
MAX_DDS_DOMAIN_ID = 232
#: What rcl reads as "no domain given" (SIZE_MAX, e.g. ROS_DOMAIN_ID=-1): the default domain.
_RCL_DEFAULT_DOMAIN_ID = 2 ** 64 - 1


class StartupError(Exception):
    """The node cannot start; ``str(error)`` is the reason, in the user's terms."""


def check_domain(environ, domain):
    """
    Refuse a domain that rcl took but a DDS middleware cannot map to ports.

    ``domain`` is what rcl read from ROS_DOMAIN_ID (``Context.get_domain_id()``, after
    ``rclpy.init``): rcl reads it as C's ``strtoul`` does (``0300`` is 192, ``0x100`` is
    256, ``-5`` wraps around), and takes ``-1`` (SIZE_MAX) as the default domain.
    ``rmw_zenoh_cpp`` has no port mapping, so any domain it is given is left to it.

    :raises StartupError: naming the value (and the domain rcl read, where they differ)
    """
    if 'zenoh' in environ.get('RMW_IMPLEMENTATION', ''):
        return
    if MAX_DDS_DOMAIN_ID < domain < _RCL_DEFAULT_DOMAIN_ID:
        value = environ.get('ROS_DOMAIN_ID', '').strip()
        read = '' if value == str(domain) else f' (rcl reads domain {domain})'
        raise StartupError(
            f'ROS_DOMAIN_ID is {value}{read}, but DDS maps a domain to UDP ports only up to '
            f'{MAX_DDS_DOMAIN_ID}: choose a domain from 0 to {MAX_DDS_DOMAIN_ID} (0 to 101 '
            'keeps clear of the ephemeral ports on Linux)')


def security_enabled(environ):
    """
    Return whether rcl enables DDS security (``ROS_SECURITY_ENABLE`` exactly ``true``).

    :raises StartupError: for a value plausibly meant as on that rcl takes as off
    """
    value = environ.get('ROS_SECURITY_ENABLE', '')
    if value == 'true':
        return True
    if value.strip().lower() in _MEANT_ON:
        raise StartupError(
            f"ROS_SECURITY_ENABLE is {value!r}, but rcl enables DDS security only when it is "
            "exactly 'true' (lower case), so it would run unsecured: set "
            'ROS_SECURITY_ENABLE=true, or unset it to run without security')
    return False


def fail_closed(environ):
    """Make rcl refuse to run unsecured once security is on (ROS_SECURITY_STRATEGY=Enforce)."""
    environ['ROS_SECURITY_STRATEGY'] = 'Enforce'


def decide_security(environ):
    """
    Decide DDS security before ``rclpy.init``, as rcl will: return whether it is on.

    The one rule of the node and of every command-line tool: with security on, rcl is
    made to refuse what it would otherwise run unsecured (:func:`fail_closed`).

    :raises StartupError: for a value plausibly meant as on that rcl takes as off
    """
    secured = security_enabled(environ)
    if secured:
        fail_closed(environ)
    return secured


def rcl_text(error):
    """Return the first line of an rcl error, without rcl's source locations."""
    text = str(error).strip().splitlines()[0] if str(error).strip() else repr(error)
    text = re.sub(r', at \S+:\d+', '', text)
    return text.replace('failed to initialize rcl: ', '').rstrip('., ')


def environment_failure(error):
    """
    Return why rcl refused this process's environment (``ROS_DOMAIN_ID=abc``), in one line.

    For a refusal that rcl also makes with no arguments at all; a tool that gives rcl
    no arguments of its own (orientation-echo, tools/cli_examples.py) has only this one.
    """
    return f'rcl refused the environment: {rcl_text(error)}'


#: How the node is given its enclave; a tool, which takes no ROS arguments, is given one by
#: :data:`TOOL_ENCLAVE` (rcl's override; without it the keystore's root enclave '/').
NODE_ENCLAVE = '--ros-args --enclave <enclave>'
TOOL_ENCLAVE = 'ROS_SECURITY_ENCLAVE_OVERRIDE=<enclave>'


def security_failure(environ, error, middleware=False, chosen=NODE_ENCLAVE):
    """
    Return why a start with DDS security on failed, naming the keystore or enclave.

    ``error`` is what rcl raised (``middleware=False``: it refused the keystore or
    enclave) or what the middleware raised creating the participant; it is quoted
    when the keystore itself looks right. ``chosen``: how an enclave is chosen.
    """
    head = 'DDS security is on (ROS_SECURITY_ENABLE=true) but '
    keystore = environ.get('ROS_SECURITY_KEYSTORE', '')
    create = f"create one with 'ros2 security create_keystore {keystore or '<dir>'}'"
    if not keystore:
        return head + f'ROS_SECURITY_KEYSTORE is not set ({create} and export its path)'
    if not os.path.isdir(keystore):
        return head + f'ROS_SECURITY_KEYSTORE {keystore!r} is not a directory ({create})'
    if not os.path.isdir(os.path.join(keystore, 'enclaves')):
        return (head + f'the keystore {keystore!r} has no enclaves/ folder, so it is not a '
                f'keystore ({create})')
    if middleware:
        return (head + 'the middleware could not create a secure participant with the '
                f'keystore {keystore!r}: {rcl_text(error)}')
    return (head + f'rcl refused the keystore {keystore!r}: {rcl_text(error)} (an enclave is '
            f"made with 'ros2 security create_enclave {keystore} <enclave>' and chosen with "
            f'{chosen})')


def tool_failure(environ, secured, error, created=False):
    """
    Return why a command-line tool could not start rclpy, or its node (``created``), in one line.

    A tool gives rcl no arguments of its own: with security on (:func:`decide_security`)
    the reason is the node's (:func:`security_failure`); else rcl refused the environment,
    or the node.
    """
    if secured:
        return security_failure(environ, error, middleware=created, chosen=TOOL_ENCLAVE)
    if created:
        return f'rcl could not create the node: {rcl_text(error)}'
    return environment_failure(error)


#: The log levels rcutils reads (in any case), as a --log-level value or after name:=.
_LOG_LEVELS = ('debug', 'info', 'warn', 'error', 'fatal', 'unset')


def _unknown_arguments_problem(args, error):
    """
    Return the reason for ROS arguments rcl does not know, or '' if ``error`` is not that.

    rcl's refusal of unknown ROS arguments is the list of them (``['--foo']``); it is
    taken as that only when every item is an argument the user gave.
    """
    try:
        unknown = ast.literal_eval(str(error).strip())
    except (ValueError, SyntaxError):
        return ''
    if not (isinstance(unknown, list) and unknown
            and all(isinstance(u, str) and u in args for u in unknown)):
        return ''
    names = ', '.join(repr(u) for u in unknown)
    what = 'argument' if len(unknown) == 1 else 'arguments'
    return (f'unknown ROS {what} {names} after --ros-args (ROS arguments are -p name:=value, '
            "--params-file FILE, -r from:=to, --log-level LEVEL, --enclave ENCLAVE; '--' "
            'ends them)')


def _unreadable_remap_problem(error):
    """Return the reason for a remap rule of the right shape that rcl cannot read, or ''."""
    found = re.search(r"Couldn't parse remap rule: '(-r|--remap) (.*?)'", str(error))
    if not found:
        return ''
    flag, rule = found[1], found[2]
    match, _, replacement = rule.partition(':=')
    if match.rpartition(':')[2] == '__ns' and not replacement.startswith('/'):
        # rcl: "Namespace not remapped to a fully qualified name" (on its log, not in error)
        fixed = '/' + replacement.rstrip('/')
        example = (f'{flag} {match}:={fixed}' if not name_reason('__ns', fixed)
                   else 'e.g. -r __ns:=/robot')
        return (f"{flag} {rule} is not a remap rule rcl can read: a namespace starts with "
                f"'/' ({example})")
    problem = _name_problem(flag, rule)
    if problem:
        return problem
    return (f'{flag} {rule} is not a remap rule rcl can read: a name is made of '
            f"letters, digits, '_', '/', '~' and '{{}}' {_REMAP_EXAMPLE}")


def _params_file_problem(path):
    """Return why ``--params-file path`` cannot be read as ROS parameters YAML, or ''."""
    if path is None:
        return '--params-file is not followed by a file'
    if not os.path.exists(path):
        return f'--params-file {path!r} does not exist'
    if not os.path.isfile(path):
        return f'--params-file {path!r} is not a file'
    try:
        with open(path, encoding='utf-8') as handle:
            tree = yaml.safe_load(handle)
    except (OSError, UnicodeDecodeError) as error:
        return f'--params-file {path!r} cannot be read: {error}'
    except yaml.YAMLError as error:
        mark = getattr(error, 'problem_mark', None)
        where = f' (line {mark.line + 1})' if mark is not None else ''
        problem = getattr(error, 'problem', None) or 'a syntax error'
        return f'--params-file {path!r} is not YAML: {problem}{where}'
    if tree is not None and not _parameters_tree(tree):   # rcl accepts an empty file
        return (f'--params-file {path!r} is not a ROS parameters file: it must map node names '
                "(or '/**') to 'ros__parameters:'")
    return ''


def _parameters_tree(tree):
    """Return whether ``tree`` maps node names, or namespaces holding them, to ros__parameters."""
    return isinstance(tree, dict) and bool(tree) and all(
        isinstance(v, dict) and ('ros__parameters' in v or _parameters_tree(v))
        for v in tree.values())


_REMAP_EXAMPLE = '(e.g. -r imu:=imu/data, or -r __ns:=/robot for the namespace)'


def name_reason(target, name):
    """
    Return why ``name`` cannot be a node's namespace (``target`` '__ns') or name ('__node').

    '' if it can (or ``target`` is neither): rclpy's validation, which rcl applies only
    when the node is created (``-r __ns:=/arm/`` passes the command line), in its words
    (e.g. "namespace must not end with a '/', unless only a '/'").
    """
    if target not in ('__ns', '__node'):
        return ''
    from rclpy.exceptions import NameValidationException
    from rclpy.validate_namespace import validate_namespace
    from rclpy.validate_node_name import validate_node_name
    try:
        (validate_namespace if target == '__ns' else validate_node_name)(name)
    except NameValidationException as error:
        return str(error).split('\n')[0].partition(': ')[2].rstrip(':')
    return ''


def _name_problem(flag, rule):
    """Return why the remap ``rule`` gives the node a namespace or name ROS refuses, or ''."""
    match, _, replacement = rule.partition(':=')
    target = match.rpartition(':')[2]
    if target == '__ns' and not replacement.startswith('/'):
        return ''   # rcl refuses it when it reads the command line (_unreadable_remap_problem)
    reason = name_reason(target, replacement)
    what = 'namespace' if target == '__ns' else 'node name'
    return f'{flag} {rule} is not a {what} ROS accepts: {reason}' if reason else ''


def name_refusal(error):
    """Return rclpy's refusal of a name made from the node's namespace and name, in one line."""
    first = str(error).split('\n')[0].rstrip(':')
    return (f"{first}, made from the node's namespace and name (shorten -r __ns:= or "
            '-r __node:=)')


def node_name_failure(args):
    """Return why a -r __ns:= or -r __node:= rule of ``args`` cannot name the node, or ''."""
    for flag, value in ros_arguments(args):
        if flag in ('-r', '--remap') and value and ':=' in value:
            problem = _name_problem(flag, value)
            if problem:
                return problem
    return ''


def _remap_problem(flag, rule):
    """Return why ``-r rule`` is not a remap rule rcl accepts, or ''."""
    if rule is None:
        return f'{flag} is not followed by a from:=to rule {_REMAP_EXAMPLE}'
    match, sep, replacement = rule.partition(':=')
    if not sep:
        return (f"{flag} {rule} is not a remap rule: it is from:=to, with ':=' between the "
                f'name and its new name {_REMAP_EXAMPLE}')
    if not match.rpartition(':')[2]:
        return f'{flag} {rule} names nothing to remap {_REMAP_EXAMPLE}'
    if not replacement:
        return f'{flag} {rule} gives {match} no new name {_REMAP_EXAMPLE}'
    return ''


def _log_level_problem(flag, level):
    """Return why ``--log-level level`` is not a level rcl accepts, or ''."""
    levels = ', '.join(_LOG_LEVELS)
    if level is None:
        return f'{flag} is not followed by a level (one of {levels}, or logger:=level)'
    _, sep, severity = level.rpartition(':=')
    if severity.lower() not in _LOG_LEVELS:
        what = f'{flag} {level}: {severity!r} is' if sep else f'{flag} {level} is'
        return f'{what} not a log level: one of {levels}, or logger:=level'
    return ''


def _enclave_problem(flag, enclave):
    """
    Return why ``--enclave enclave`` is not an enclave path rcl accepts, or ''.

    rcl checks the path before the keystore, as a namespace (``rcl_validate_enclave_name``,
    which allows more characters than a namespace has: the length is left to rcl) and says
    only "context name must be absolute... Invalid index: 0"; the reason is rclpy's.
    """
    if not enclave:
        return f'{flag} is not followed by an enclave path (e.g. /orientation_node)'
    reason = name_reason('__ns', enclave)
    if not reason or 'exceed' in reason:
        return ''
    fixed = '/' + '/'.join(p for p in enclave.split('/') if p)
    example = f'{flag} {fixed}' if not name_reason('__ns', fixed) else 'e.g. /orientation_node'
    reason = reason.replace('namespace', 'an enclave path', 1)
    return f'{flag} {shlex.quote(enclave)}: {reason} ({example})'


def _rule_problem(flag, rule):
    """Return why ``-p rule`` (or -r, --log-level, --enclave) is not what rcl accepts, or ''."""
    if flag in ('-r', '--remap'):
        return _remap_problem(flag, rule)
    if flag == '--log-level':
        return _log_level_problem(flag, rule)
    if flag in ('-e', '--enclave'):
        return _enclave_problem(flag, rule)
    if flag in ('--log-file-name', '--log-config-file'):
        return '' if rule is not None else f'{flag} is not followed by a file name'
    if rule is None:
        return f'{flag} is not followed by a name:=value rule'
    name, sep, value = rule.partition(':=')
    if not sep:
        return (f'{flag} {rule} is not a parameter rule: it is name:=value, with \':=\' '
                'between the name and the value')
    if not name:
        return f'{flag} {rule} names no parameter (a rule is name:=value)'
    if not value.strip():
        return (f'{flag} {rule} gives {name} no value (a rule is name:=value; an empty string '
                f"is written {flag} {name}:=\"''\")")
    try:
        yaml.safe_load(value)
    except yaml.YAMLError:
        return f'{flag} {rule}: the value {value!r} is not YAML'
    return ''


def init_failure(args, environ, secured, error, environment=False):
    """
    Return why rcl refused to start (``rclpy.init`` raised ``error``), in the user's terms.

    rcl reads the command line before the keystore, so the first bad ``-p`` rule or
    params file of ``args`` is named first, then ROS arguments rcl does not know; then,
    with security on, what is wrong with the keystore (:func:`security_failure`); else
    rcl's own words, about the
    environment when ``environment`` (rcl refuses it with no arguments too, e.g.
    ``ROS_DOMAIN_ID=abc``), else about the command line.
    """
    for flag, value in ros_arguments(args):
        if flag == '--params-file':
            problem = _params_file_problem(value)
        else:
            problem = _rule_problem(flag, value)
        if problem:
            return problem
    problem = _unknown_arguments_problem(args, error) or _unreadable_remap_problem(error)
    if problem:
        return problem
    if secured:
        return security_failure(environ, error)
    if environment:
        return environment_failure(error)
    return f'rcl refused the command line: {rcl_text(error)}'


def unknown_parameters(given, known):
    """
    Return the warning for parameters given at start that the node does not have, or ''.

    ``given``: the names given (params files, -p); ``known``: every name the node
    declared once its construction was complete. Each unknown name is listed with the
    closest known name (difflib), when one is close.
    """
    parts = [with_closest(name, known) for name in sorted(set(given) - set(known))]
    if not parts:
        return ''
    return ('ignored parameters this node does not have: ' + ', '.join(parts))


@contextlib.contextmanager
def held_stderr():
    """
    Hold what is written to stderr (fd 2, also by rcl and the middleware) in the block.

    Written out when the block ends, except when it ends with :class:`StartupError`:
    then the caller's one line replaces rcl's own lines about the same failure.
    """
    sys.stderr.flush()
    try:
        saved = os.dup(2)
    except OSError:   # no stderr at all (closed): nothing to hold
        yield
        return
    held = tempfile.TemporaryFile()
    os.dup2(held.fileno(), 2)
    keep = True
    try:
        yield
    except StartupError:
        keep = False
        raise
    finally:
        sys.stderr.flush()
        os.dup2(saved, 2)
        os.close(saved)
        if keep:
            held.seek(0)
            with os.fdopen(os.dup(2), 'wb') as out:
                out.write(held.read())
        held.close()
