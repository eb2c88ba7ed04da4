"""Reading the Can-Do release: its data page, its images and our annotation overlay."""

from cando_sim.release.page import DATA_PAGE, RawRow, read_page
from cando_sim.release.records import RowError, row_to_scene
from cando_sim.release.source import DEFAULT_SOURCE, ReleaseLoad, find_data_dir, load_release

__all__ = [
    "DATA_PAGE",
    "DEFAULT_SOURCE",
    "RawRow",
    "ReleaseLoad",
    "RowError",
    "find_data_dir",
    "load_release",
    "read_page",
    "row_to_scene",
]
