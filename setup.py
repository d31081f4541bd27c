"""Packaging beyond pyproject.toml: the top-level recipes/ and schemas/ folders, the single
source of both, ship inside the wheel as democollect/bundled/recipes and .../schemas
(read through democollect.resources); the web headset's built page (democollect/web/static,
built from web/ and checked in) ships as package data."""

from setuptools import find_packages, setup

BUNDLED = {"democollect.bundled.recipes": "recipes", "democollect.bundled.schemas": "schemas"}

setup(
    packages=find_packages(include=["democollect*"]) + list(BUNDLED),
    package_dir=BUNDLED,
    package_data={"democollect.bundled.recipes": ["*.yaml"], "democollect.bundled.schemas": ["*/*.json"],
                  "democollect.web": ["static/*.html", "static/*.js", "static/*.css"]},
    include_package_data=False,
)
