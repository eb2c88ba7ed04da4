"""The version of the symbolic domain: bumped on every change to what a plan's symbolic verdict is.

Results record it with every eval row, beside the physics version, so a symbolic verdict
is never compared across domains that judged differently. History:

* 1: the native executor and the unified-planning domain of the first release.
"""

DOMAIN_VERSION = 1
