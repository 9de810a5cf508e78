"""Where the tests' own files live."""
from pathlib import Path

TESTS_ROOT = Path(__file__).resolve().parent.parent
REPO_ROOT = TESTS_ROOT.parent
FIXTURES = TESTS_ROOT / "fixtures"
GOLDEN = FIXTURES / "golden"
