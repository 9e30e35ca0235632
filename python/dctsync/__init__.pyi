# Type stubs of the dctsync package (the signatures help() and editors show).
import os
from typing import Any, Callable, Mapping, Optional, Union

import numpy as np
import numpy.typing as npt

from . import config as config

__version__: str

Config = Union[Mapping[str, Any], str, os.PathLike[str], None]
Sets = Optional[Mapping[str, Any]]
Folder = Union[str, os.PathLike[str], None]
Columns = dict[str, npt.NDArray[Any]]

class InputError(ValueError):
    field: Optional[str]
    value: Optional[str]
    unit: Optional[str]
    rule: Optional[str]
    def __init__(self, message: str, field: Optional[str] = ..., value: Optional[str] = ...,
                 unit: Optional[str] = ..., rule: Optional[str] = ...) -> None: ...

class Result(dict[str, Any]):
    exit_status: int
    messages: list[str]
    def __init__(self, document: Mapping[str, Any], exit_status: int, messages: list[str]) -> None: ...

def design(config: Config = ..., set: Sets = ..., *, out: Folder = ...) -> Result: ...
def simulate(config: Config = ..., set: Sets = ..., *, scenario: Optional[str] = ..., open_loop: bool = ...,
             trace: bool = ..., tooth_offsets: Optional[int] = ..., out: Folder = ...) -> Result: ...
def reproduce(config: Config = ..., set: Sets = ..., *, out: Folder = ...) -> Result: ...
def tune(config: Config = ..., set: Sets = ..., *, solver: Optional[str] = ..., max_evals: Optional[int] = ...,
         seed: Optional[int] = ..., pareto: Optional[int] = ...,
         progress: Optional[Callable[[dict[str, Any]], Any]] = ..., out: Folder = ...) -> Result: ...
def calibrate(config: Config = ..., set: Sets = ..., *, solver: Optional[str] = ..., max_evals: Optional[int] = ...,
              seed: Optional[int] = ..., progress: Optional[Callable[[dict[str, Any]], Any]] = ...,
              out: Folder = ...) -> Result: ...
def sweep(config: Config = ..., set: Sets = ..., *, jobs: Optional[int] = ...,
          progress: Optional[Callable[[dict[str, Any]], Any]] = ..., out: Folder = ...) -> Result: ...
def scenarios() -> dict[str, str]: ...
