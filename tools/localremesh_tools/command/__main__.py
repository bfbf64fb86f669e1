"""pvpython -m localremesh_tools.command IN OUT ... (the plugin from --plugin or $LOCALREMESH_PLUGIN)."""
import sys

from . import main

sys.exit(main(sys.argv[1:]))
