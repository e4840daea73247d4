# slab.mk - check steps of issue #11 (contract, streaming slabs, nothing lost), appended to CHECK_STEPS.
#
#   make contract-check   every public function has a contract test (tools/check-contract.sh), and
#                         the script is proved to fail on a test file missing one (~1 s)
#   make atomic-write     tools killed mid-write leave the previous output intact (~15 s)
#   make slab-demo        a 640 MiB raw volume rendered with --slab under a 600 MiB ulimit -v; the
#                         whole-volume path fails cleanly under the same limit (~40 s)
# Each runs the plain (never the AddressSanitizer) host tool of $(BUILD)/host.
.PHONY: contract-check atomic-write slab-demo

SLAB_VSH := $(BUILD)/host/vsh
SLAB_WORK := $(BUILD)/slab
MAKE_BIG_VOLUME := $(SLAB_WORK)/make_big_volume

contract-check:
	@sh tools/check-contract.sh
	@mkdir -p $(SLAB_WORK)
	@sed 's/vsh_render_workspace_bound(/vsh_render_workspace_bound_REMOVED(/g' tests/test_contract.c > $(SLAB_WORK)/contract_missing_one.c
	@if sh tools/check-contract.sh $(SLAB_WORK)/contract_missing_one.c > /dev/null 2>&1; then \
	    echo "contract-check: FAILED: the check passed a test file missing vsh_render_workspace_bound"; exit 1; \
	else echo "contract-check: a test file without vsh_render_workspace_bound is rejected, as it must be"; fi

$(MAKE_BIG_VOLUME): tests/slab/make_big_volume.c
	@mkdir -p $(@D)
	$(CC) -std=c99 -O2 -Wall -Wextra -Werror $< -o $@

atomic-write:
	@$(MAKE) --no-print-directory SAN= $(SLAB_VSH)
	@sh tests/slab/test_atomic_write.sh $(SLAB_VSH) $(SLAB_WORK)/atomic

slab-demo: $(MAKE_BIG_VOLUME)
	@$(MAKE) --no-print-directory SAN= $(SLAB_VSH)
	@sh tests/slab/slab_demo.sh $(SLAB_VSH) $(MAKE_BIG_VOLUME) $(SLAB_WORK)/demo $(CURDIR)/../shared

CHECK_STEPS += contract-check atomic-write slab-demo
