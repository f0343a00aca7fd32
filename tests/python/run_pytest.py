"""ctest's entry to the Python tests: runs pytest on tests/python, or prints why it cannot and
exits 77 (ctest SKIP_RETURN_CODE) when pytest or numpy is not installed. A module that was built but
does not import is a failure, not a skip (it would hide, e.g., a type registered twice)."""
import importlib.util
import subprocess
import sys

SKIP = 77


def main() -> int:
    test_dir = sys.argv[1]
    for name, package in (("pytest", "python3-pytest"), ("numpy", "python3-numpy")):
        if importlib.util.find_spec(name) is None:
            print(f"SKIPPED: {name} is not installed for {sys.executable} (Debian: apt-get install {package})")
            return SKIP
    return subprocess.call([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", test_dir])


if __name__ == "__main__":
    sys.exit(main())
