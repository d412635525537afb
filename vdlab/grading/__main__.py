"""``python -m vdlab.grading COURSE ASSIGNMENT``: see vdlab/grading/autograde.py."""

# vdlab extra: grading

from vdlab.grading.autograde import main

if __name__ == "__main__":  # importing the package's modules (tests do) must not run it
    raise SystemExit(main())
