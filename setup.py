"""Build hook: copy the example worlds and the project's data files into the package (clarinav/_bundled).

The repository keeps one copy of each file at the paths its docs and tests name (worlds/, data/); a wheel needs
them inside the package, so `pip install` alone gives the demo, `--world office` and the default models'
training data (see clarinav.resources). Everything else about the package is in pyproject.toml.
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
BUNDLED = {"worlds": ("*.yaml",), "data": ("*.jsonl",)}


class BuildWithExamples(build_py):
    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):
            return  # an editable install reads the checkout's own worlds/ and data/
        target = Path(self.build_lib) / "clarinav" / "_bundled"
        for folder, patterns in BUNDLED.items():
            for pattern in patterns:
                self.mkpath(str(target / folder))
                for source in sorted((ROOT / folder).glob(pattern)):
                    self.copy_file(str(source), str(target / folder / source.name), preserve_mode=False)


setup(cmdclass={"build_py": BuildWithExamples})
