# tests/badinput/badinput.mk - the bad-input corpus (tests/badinput/cases.txt) against vsh, plain and under ASan + UBSan.
#
#   make badinput   every case with $(BUILD)/host/vsh, then with $(BUILD)/host-san/vsh
#                   (built here with SAN=1); a make check step.  Each run takes BADINPUT_JOBS
#                   cases at a time (default: JOBS, every CPU; BADINPUT_JOBS=1 for one by one).
BADINPUT_JOBS ?= $(JOBS)

.PHONY: badinput
badinput:
	@$(MAKE) --no-print-directory tools
	@$(MAKE) --no-print-directory SAN=1 tools
	@echo "== bad-input corpus: $(BUILD)/host/vsh"
	@t0=$$(date +%s); BADINPUT_JOBS=$(BADINPUT_JOBS) sh tests/badinput/run.sh $(BUILD)/host/vsh > $(BUILD)/badinput.log 2>&1 \
	    || { grep -v '^ok ' $(BUILD)/badinput.log; exit 1; }; \
	echo "$$(tail -n 1 $(BUILD)/badinput.log), in $$(( $$(date +%s) - t0 )) s"
	@echo "== bad-input corpus: $(BUILD)/host-san/vsh (AddressSanitizer + UndefinedBehaviorSanitizer)"
	@t0=$$(date +%s); BADINPUT_JOBS=$(BADINPUT_JOBS) sh tests/badinput/run.sh $(BUILD)/host-san/vsh > $(BUILD)/badinput-san.log 2>&1 \
	    || { grep -v '^ok ' $(BUILD)/badinput-san.log; exit 1; }; \
	echo "$$(tail -n 1 $(BUILD)/badinput-san.log), in $$(( $$(date +%s) - t0 )) s"

CHECK_STEPS += badinput
