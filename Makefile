# tuvgen: make derive [N=5] [CABLE=crossflow,distributed] [AOA=atan-dir] [ADDED_MASS=local] [WING=stall] [WATER=moving] | make check-generated | make test | make bench | make docs
# the project's environment when there is one (.ci/run makes .venv), else the python3 on PATH
PY ?= $(if $(wildcard .venv/bin/python),.venv/bin/python,python3)
ORDERS := 1 2 3 5
N ?= $(ORDERS)
# cable model: drag law dissertation | crossflow, force placement lumped | distributed (derive/lagrange.py);
# the default is the dissertation's, written to generated/n{N}/, any other to generated/n{N}_{drag}_{placement}/
CABLE ?= dissertation,lumped
# physics options beyond the dissertation (tuvgen/model/options.py), default off: any other is written to
# generated/n{N}_{words}/, e.g. make derive N=1 AOA=atan-dir -> generated/n1_dissertation_lumped_aoa-atan-dir/
AOA ?= atan
ADDED_MASS ?= depth0
WING ?= linear
WATER ?= still
# SymPy's internal ordering must not depend on the hash seed: regeneration is byte-identical.
export PYTHONHASHSEED = 0

.PHONY: setup derive check-generated test bench linearize reproduce clean-cache docs

setup:
	$(PY) -m pip install -e '.[derive,test]'

derive:
	$(PY) -m derive.emit $(foreach n,$(N),--n $(n)) --cable $(CABLE) --aoa $(AOA) --added-mass $(ADDED_MASS) --wing $(WING) --water $(WATER)

check-generated:
	$(PY) -m derive.emit --check $(foreach n,$(ORDERS),--n $(n))

# the suite on every core (pytest-xdist, the test extra): TEST_JOBS=0 runs it in one process
TEST_JOBS ?= auto
test:
	$(PY) -m pytest -q -n $(TEST_JOBS) --dist loadgroup

bench:
	$(PY) bench/bench_model.py
	$(PY) bench/bench_roa.py
	$(PY) bench/bench_stiff.py
	$(PY) bench/bench_simulate.py
	$(PY) bench/bench_studies.py
	$(PY) bench/bench_sea.py
	$(PY) bench/bench_waves.py

linearize:
	$(PY) -m tuvgen.linearize --case C2

reproduce:
	$(PY) -m tuvgen.reproduce --out report

clean-cache:
	rm -rf $${TUVGEN_CACHE:-$$HOME/.cache/tuvgen}

# the documentation site into site/ (pip install -e '.[docs]'); --strict: a warning or a broken internal link fails
docs:
	NO_MKDOCS_2_WARNING=1 $(PY) -m mkdocs build --strict
