# tests/badinput/badinput.mk - the bad-input corpus (tests/badinput/cases.txt) against vsh, plain and under ASan + UBSan.
#
#   make badinput   every case with $(BUILD)/host/vsh, then with $(BUILD)/host-san/vsh
#                   (built here with SAN=1); a make check step.

.PHONY: badinput
badinput:
	@$(MAKE) --no-print-directory tools
	@$(MAKE) --no-print-directory SAN=1 tools
	@echo "== bad-input corpus: $(BUILD)/host/vsh"
	@sh tests/badinput/run.sh $(BUILD)/host/vsh > $(BUILD)/badinput.log 2>&1 \
	    || { grep -v '^ok ' $(BUILD)/badinput.log; exit 1; }
	@tail -n 1 $(BUILD)/badinput.log
	@echo "== bad-input corpus: $(BUILD)/host-san/vsh (AddressSanitizer + UndefinedBehaviorSanitizer)"
	@sh tests/badinput/run.sh $(BUILD)/host-san/vsh > $(BUILD)/badinput-san.log 2>&1 \
	    || { grep -v '^ok ' $(BUILD)/badinput-san.log; exit 1; }
	@tail -n 1 $(BUILD)/badinput-san.log

CHECK_STEPS += badinput
