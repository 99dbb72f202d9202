# An example CI workflow: build gazelab on Debian 12 and run every shipped scenario against its expect: list.
# `gazelab test` exits 1 when an expectation fails (the job fails), writes JUnit XML for the CI's test view, and
# keeps the run folders of the failures (uploaded here with their report pages).
name: scenarios
on: [push, pull_request]
jobs:
  scenarios:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates sudo
      - uses: actions/checkout@v4
      - name: Install and build
        run: scripts/build.sh
      - name: Run the scenarios and check their expectations
        run: build/gazelab test scenarios/ -j "$(nproc)" --junit junit.xml --out runs/ci
      - name: Keep the JUnit XML and the failures' run folders
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: scenario-results
          path: |
            junit.xml
            runs/ci
          if-no-files-found: ignore
