"""The meshes the package's tests share, built once per test module: the jittered
block with arrays of every kind, and the block through each stage."""
import kuhn
import localremesh as lr
import pytest

from stagetest import with_arrays


@pytest.fixture(scope="module")
def block():
    return with_arrays(*kuhn.jittered_block(6))


@pytest.fixture(scope="module")
def remeshed(block):
    return lr.local_remesh(block)


@pytest.fixture(scope="module")
def repaired(block):
    return lr.remove_degenerate(block)


@pytest.fixture(scope="module")
def reconnected(block):
    return lr.reconnect(block)
