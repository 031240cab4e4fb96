#!/usr/bin/env python3
"""flightsim against JSBSim on JSBSim's own aircraft (issue 28, Deliver item 3).

Run with the Python that has the `jsbsim` package (1.3.3), from the repository root:

  tools/jsbsim_compare.py fleet                         which folders are airplanes, gliders
  tools/jsbsim_compare.py forces c172x --states 200     random states set in JSBSim, its loads
  tools/jsbsim_compare.py trim c172x                    JSBSim's FGTrim, 5000 ft, 50..350 KCAS
  tools/jsbsim_compare.py accelerations c172x --state T.json   JSBSim's udot..rdot at a state
  tools/jsbsim_compare.py timing c172x                  load + FGTrim + FGLinearization, s
  tools/jsbsim_compare.py report --out docs/jsbsim-fleet.md    everything, as the table

Every output is JSON in SI units and radians, body axes x forward, y right, z down, loads about
the centre of mass. docs/jsbsim-fleet.md says how each quantity is obtained from JSBSim.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from jsbsim_compare.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
