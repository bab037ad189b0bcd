"""The scoretrack command: `python3 -m scoretrack ARGS` and the `scoretrack` console script run the CLI
installed with the package (the same binary, options and exit codes as a CMake or .deb install)."""

import os
import sys
from pathlib import Path

# pip installs the CLI as a prefix inside the package: bin/scoretrack, share/scoretrack/{configs,scripts}.
_PREFIX = Path(__file__).resolve().parent / "_prefix"


def binary() -> Path:
    """The path of the packaged `scoretrack` executable."""
    return _PREFIX / "bin" / "scoretrack"


def main() -> None:
    exe = binary()
    if not os.access(exe, os.X_OK):
        sys.stderr.write(f"[error] scoretrack: the packaged command {exe} is missing; reinstall the package\n")
        sys.exit(1)
    # The process becomes the CLI: signals, exit codes and the terminal are its own.
    os.execv(str(exe), [str(exe), *sys.argv[1:]])


if __name__ == "__main__":
    main()
