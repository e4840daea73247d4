# fault.mk - fault injection as SQLite does it: the tool's I/O layer (tools/vsh/base/sys_io.cpp) rebuilt
# so the Nth open, read, write, fsync, rename or allocation fails, and a bounded sweep over N.
#
#   make fault-check   builds $(BUILD)/host/vsh-fault (every tool object of the host build, with
#                      sys_io.o compiled again with VSH_FAULT_INJECTION and an operator new that
#                      can fail), then tests/fault/sweep.sh: vsh render, vsh gen and --write-vshn
#                      with each fault; prints the count of injected faults survived, fails on any
#                      loss (a zero exit for a lost write, more than one error line, an output
#                      neither the old nor the complete new file, a temporary left behind).
.PHONY: fault-check

FAULT_VSH := $(BUILD)/host/vsh-fault
FAULT_OBJ := $(BUILD)/host/obj-fault/sys_io.o $(BUILD)/host/obj-fault/fault_alloc.o
FAULT_TOOL_OBJ = $(filter-out $(BUILD)/host/obj/vsh/base/sys_io.o,$(patsubst tools/vsh/%.cpp,$(BUILD)/host/obj/vsh/%.o,$(TOOL_SRC)))

$(BUILD)/host/obj-fault/sys_io.o: tools/vsh/base/sys_io.cpp tools/vsh/base/sys_io.hpp tools/vsh/base/error.hpp
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS_TOOL) -DVSH_FAULT_INJECTION -c $< -o $@

$(BUILD)/host/obj-fault/fault_alloc.o: tests/fault/fault_alloc.cpp
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS_TOOL) -c $< -o $@

$(FAULT_VSH): $(FAULT_OBJ) $(FAULT_TOOL_OBJ) $(BUILD)/host/libvolshade.a
	$(CXX) $(FAULT_TOOL_OBJ) $(FAULT_OBJ) $(BUILD)/host/libvolshade.a $(TOOL_LIBS) -o $@

fault-check:
	@$(MAKE) --no-print-directory SAN= $(FAULT_VSH)
	@sh tests/fault/sweep.sh $(FAULT_VSH) $(BUILD)/fault

CHECK_FULL_STEPS += fault-check
