"""What operators write: the operation language, read safely and checked against its models.

``load_operation(path)`` is the entry point: it returns a :class:`LoadResult` holding the
validated :class:`Operation` (only when there is no error), every problem found as a located
Diagnostic, and the source trees that map any model path back to a file, line and column.
"""

from r2op.language.load import LoadResult, load_operation, load_operation_text
from r2op.language.models import Operation, Scene, SceneObject
from r2op.language.source import SourceTree, YamlLimits, parse_yaml, read_yaml

__all__ = [
    "LoadResult",
    "Operation",
    "Scene",
    "SceneObject",
    "SourceTree",
    "YamlLimits",
    "load_operation",
    "load_operation_text",
    "parse_yaml",
    "read_yaml",
]
