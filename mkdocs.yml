# The documentation site: docs/build-site.sh stages README.md (as the home page), docs/ and
# the Doxygen API reference into build/site-src and builds build/site from it, strictly.
site_name: dpc
site_description: Delay-compensating predictive attitude control for unmanned helicopters
docs_dir: build/site-src
site_dir: build/site
strict: true
use_directory_urls: false
theme:
  name: mkdocs
  highlightjs: false
nav:
  - Home: index.md
  - The paper study: paper-study.md
  - Studies and scenario files: studies.md
  - Design: design.md
  - Robustness: robustness.md
  - Switching designs: switching.md
  - The C API: c-api.md
  - Python: python.md
  - Firmware: firmware.md
  - Performance: performance.md
  - Verification: verification.md
  - Architecture: architecture.md
  - The specification: model.md
