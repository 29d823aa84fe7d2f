"""``python -m bakebot``: the ``bakebot`` command."""

from bakebot.cli import main

if __name__ == "__main__":
    main()
