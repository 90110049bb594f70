import sys

from dialoguestl.cli import main

sys.exit(main())
