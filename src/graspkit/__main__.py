"""``python -m graspkit``: the command line."""

from graspkit.cli import main

main()
