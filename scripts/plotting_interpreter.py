"""The interpreter rule of scoretrack's plotting scripts, the one `scoretrack eval --render-curves`,
`render` and `tune --report` apply: $SCORETRACK_PYTHON, else /usr/bin/python3 (Debian's python3-matplotlib
belongs to it), else the interpreter that started the script.

Imported by render_curves.py, render_scene.py, plot_sweep.py and plot_detector_stats.py from the folder
they stand in (scripts/ of the checkout, PREFIX/share/scoretrack/scripts after `cmake --install`); the pip
package ships it as scoretrack._plotting_interpreter beside scoretrack._render_curves. Standard library
only: it runs before the rule's interpreter has been chosen.
"""
import os
import shutil
import sys


def scoretrack_python():
    """The interpreter the rule chooses (a path, or a command name resolved on the PATH)."""
    want = os.environ.get("SCORETRACK_PYTHON") or ("/usr/bin/python3" if os.access("/usr/bin/python3", os.X_OK) else "")
    return (shutil.which(want) or want) if want else sys.executable


def run_under_scoretrack_python():
    """Started by another interpreter (pyenv's, conda's `python3` on the PATH): runs again under the rule's."""
    want = scoretrack_python()
    if os.path.abspath(want) != os.path.abspath(sys.executable) and os.environ.get("SCORETRACK_PYTHON_REEXEC") != want:
        os.environ["SCORETRACK_PYTHON_REEXEC"] = want
        os.execv(want, [want] + sys.argv)


def matplotlib_missing(script):
    """The error message: names the interpreter and the install command that gives it matplotlib."""
    exe = sys.executable
    if os.path.abspath(exe) == "/usr/bin/python3" or os.path.realpath(exe).startswith("/usr/bin/python3"):
        how = "apt-get install python3-matplotlib"
    else:
        how = ("%s -m pip install matplotlib, or set SCORETRACK_PYTHON to an interpreter that has it "
               "(unset, /usr/bin/python3 is used, for which: apt-get install python3-matplotlib)" % exe)
    return "%s: matplotlib is missing for %s; install it with: %s" % (script, exe, how)
