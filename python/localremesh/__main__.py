"""python3 -m localremesh: the command (localremesh.cli)."""
import sys

from .cli import main

sys.exit(main())
