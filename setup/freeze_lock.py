"""Write requirements.lock from `pip freeze` of the venv, leaving out the ROS wheels' embedded
egg-info distributions (e.g. `std_msgs` inside `ros-std-msgs`), which are not on PyPI."""

import subprocess
import sys

lines = subprocess.run([sys.executable, "-m", "pip", "freeze", "--exclude-editable"], check=True,
                       capture_output=True, text=True).stdout.splitlines()
names = {line.split("==")[0].lower().replace("_", "-") for line in lines if "==" in line}
keep = [line for line in lines if "==" in line
        and "ros-" + line.split("==")[0].lower().replace("_", "-") not in names]
print("# Exact versions of every package (setup/bootstrap.sh --relock rewrites this file).")
print("\n".join(sorted(keep, key=str.lower)))
