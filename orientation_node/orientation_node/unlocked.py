"""
A service's take and send with the interpreter lock released around rcl.

rclpy 7 (Jazzy) holds the interpreter lock through ``rcl_take_request_with_info`` and
``rcl_send_response``, that is through the middleware's deserialization of a request and
its serialization and write of the response: 35-75 ms each for 1 000 000 points here
(24 MB), during which no other thread of the node can run a line of Python, and the
/tf re-stamp and the topic inputs wait (bench/where_the_time_goes.md).

:class:`ServiceIO` does what rclpy's ``Service.service_take_request`` and
``service_send_response`` do, with the same functions: rclpy's generated C functions
of the message type (found in the capsules of its class, as rclpy finds them) to
create, convert and destroy the C message, and the two rcl functions, called through
:mod:`ctypes`, which releases the interpreter lock for the length of a foreign call.
The conversions to and from Python objects keep the lock, as in rclpy; they run the
message classes' Python code for every element, so the lock is handed over every
``sys.getswitchinterval()`` there.

:func:`release` empties a message's long lists a slice at a time, so that freeing a
million Point objects (one C cascade of 50-60 ms that holds the lock, when the last
reference to their list goes) is cut into short pieces.

Only the services of :mod:`orientation_node.batch`'s threads use this; when the rcl
library or the capsules cannot be found (another rclpy), :func:`service_io` returns
None and rclpy's own take and send are used.
"""

import ctypes
import warnings

__all__ = ['ServiceIO', 'release', 'service_io']

_RET_OK = 0
_RET_TIMEOUT = 2
_RET_SERVICE_TAKE_FAILED = 601

#: Elements freed per slice by :func:`release` (about 1 ms of Point objects here).
RELEASE_CHUNK = 16384


class _RequestId(ctypes.Structure):
    """rmw_request_id_t (rmw/types.h, Jazzy: a 16-byte writer GUID)."""

    _fields_ = [('writer_guid', ctypes.c_uint8 * 16), ('sequence_number', ctypes.c_int64)]


class _ServiceInfo(ctypes.Structure):
    """rmw_service_info_t (rmw/types.h)."""

    _fields_ = [('source_timestamp', ctypes.c_int64),
                ('received_timestamp', ctypes.c_int64),
                ('request_id', _RequestId)]


class _ErrorString(ctypes.Structure):
    """rcutils_error_string_t (RCUTILS_ERROR_MESSAGE_MAX_LENGTH 1024)."""

    _fields_ = [('text', ctypes.c_char * 1024)]


class _Rcl:
    """The two rcl functions and the error string, loaded once."""

    def __init__(self):
        # already loaded by rclpy under these names: dlopen returns the same libraries
        rcl = ctypes.CDLL('librcl.so')
        rcutils = ctypes.CDLL('librcutils.so')
        self.take = rcl.rcl_take_request_with_info
        self.take.argtypes = [ctypes.c_void_p, ctypes.POINTER(_ServiceInfo), ctypes.c_void_p]
        self.take.restype = ctypes.c_int32
        self.send = rcl.rcl_send_response
        self.send.argtypes = [ctypes.c_void_p, ctypes.POINTER(_RequestId), ctypes.c_void_p]
        self.send.restype = ctypes.c_int32
        self._error = rcutils.rcutils_get_error_string
        self._error.argtypes = []
        self._error.restype = _ErrorString
        self._reset = rcutils.rcutils_reset_error
        self._reset.argtypes = []
        self._reset.restype = None

    def error(self):
        """Return rcl's error message and reset it."""
        text = self._error().text.decode(errors='replace')
        self._reset()
        return text


_capsule_pointer = ctypes.pythonapi.PyCapsule_GetPointer
_capsule_pointer.argtypes = [ctypes.py_object, ctypes.c_char_p]
_capsule_pointer.restype = ctypes.c_void_p


class _MessageType:
    """The generated C functions of one message class (rclpy's capsules)."""

    def __init__(self, cls):
        meta = type(cls)
        if getattr(meta, '_CREATE_ROS_MESSAGE', None) is None:
            meta.__import_type_support__()

        def function(name, prototype):
            return prototype(_capsule_pointer(getattr(meta, name), None))

        # C only: called with the lock released
        self.create = function('_CREATE_ROS_MESSAGE', ctypes.CFUNCTYPE(ctypes.c_void_p))
        self.destroy = function('_DESTROY_ROS_MESSAGE',
                                ctypes.CFUNCTYPE(None, ctypes.c_void_p))
        # they make and read Python objects: called with the lock held
        self.to_py = function('_CONVERT_TO_PY',
                              ctypes.PYFUNCTYPE(ctypes.py_object, ctypes.c_void_p))
        self.from_py = function('_CONVERT_FROM_PY', ctypes.PYFUNCTYPE(
            ctypes.c_bool, ctypes.py_object, ctypes.c_void_p))

    def new(self):
        pointer = self.create()
        if not pointer:
            raise MemoryError('could not create a C message')
        return pointer


class ServiceIO:
    """Take requests and send responses of one service type, rcl unlocked."""

    def __init__(self, srv_type, rcl):
        self.request = _MessageType(srv_type.Request)
        self.response = _MessageType(srv_type.Response)
        self._response_type = srv_type.Response
        self._rcl = rcl

    def take(self, handle):
        """
        Take one request from the rclpy service ``handle`` (held by the caller).

        Return ``(request, request_id)``, or None when there was none to take.
        """
        message = self.request.new()
        try:
            info = _ServiceInfo()
            ret = self._rcl.take(handle.pointer, ctypes.byref(info), message)
            if ret == _RET_SERVICE_TAKE_FAILED:
                return None
            if ret != _RET_OK:
                raise RuntimeError(f'service failed to take request: {self._rcl.error()}')
            return self.request.to_py(message), info.request_id
        finally:
            self.request.destroy(message)

    def send(self, handle, response, request_id):
        """
        Send ``response`` to the request ``request_id`` through ``handle`` (held).

        Return False, with rclpy's warning, when the middleware gave up on a client it
        no longer sees; True when sent.
        """
        if type(response) is not self._response_type:
            # the generated conversion asserts the exact type: the process would abort
            raise TypeError(f'a response must be a {self._response_type.__name__}, got '
                            f'{type(response).__name__}')
        message = self.response.new()
        try:
            if not self.response.from_py(response, message):
                raise RuntimeError('could not convert the response')
            ret = self._rcl.send(handle.pointer, ctypes.byref(request_id), message)
            if ret == _RET_TIMEOUT:
                warnings.warn(f'failed to send response (timeout): {self._rcl.error()}',
                              RuntimeWarning, stacklevel=2)
                return False
            if ret != _RET_OK:
                raise RuntimeError(f'failed to send response: {self._rcl.error()}')
            return True
        finally:
            self.response.destroy(message)


_RCL = []


def service_io(srv_type):
    """Return a :class:`ServiceIO` for ``srv_type``, or None when it cannot be set up."""
    try:
        if not _RCL:
            _RCL.append(_Rcl())
        return ServiceIO(srv_type, _RCL[0])
    except (OSError, AttributeError, TypeError, ValueError):
        return None


def release(*messages):
    """Empty the long lists held by ``messages`` a slice at a time (see the module)."""
    for message in messages:
        for name in getattr(message, '__slots__', ()):
            value = getattr(message, name, None)
            if isinstance(value, list):
                while len(value) > RELEASE_CHUNK:
                    del value[-RELEASE_CHUNK:]
