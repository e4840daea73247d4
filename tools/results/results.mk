# tools/results/results.mk - make results: run every measuring target, then write docs/results.md and the README's figure rows.
#
#   make results            framecost, bench (with bench-frames), crosscheck, cacheprof, then
#                           tools/results/results.py (31 minutes on 2 busy cores, 18 Dec)
#   make results-write      only the last step, from the JSON already in build/
#   make results-selftest   the generator against made-up JSON (part of make check)
RESULTS_PY := tools/results/results.py

.PHONY: results results-write results-selftest
results: deps
	@$(MAKE) --no-print-directory framecost
	@$(MAKE) --no-print-directory bench
	@$(MAKE) --no-print-directory crosscheck
	@$(MAKE) --no-print-directory all
	@mkdir -p $(BUILD)/cacheprof
	$(VSH) cacheprof --json > $(BUILD)/cacheprof/cacheprof.json.tmp && \
	    mv $(BUILD)/cacheprof/cacheprof.json.tmp $(BUILD)/cacheprof/cacheprof.json
	@$(MAKE) --no-print-directory results-write

results-write:
	python3 $(RESULTS_PY) --build $(BUILD) --readme README.md --out docs/results.md

results-selftest:
	@python3 tests/results/test_results.py

CHECK_STEPS += results-selftest
