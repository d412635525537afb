"""``python -m vdlab.grading COURSE ASSIGNMENT``: see vdlab/grading/autograde.py."""

from vdlab.grading.autograde import main

raise SystemExit(main())
