"""`python3 -m orowan.figures STORE --out DIRECTORY`: the study's figures (orowan.figures)."""
import sys

from orowan.figures import main

sys.exit(main())
