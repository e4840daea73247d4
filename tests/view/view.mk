# tests/view/view.mk - `vsh view` in a real window under Xvfb: scripted input, screenshots byte-identical to vsh render.
#
#   make view-check   tests/view/run.sh with $(BUILD)/host/vsh (plain), then with the ASan +
#                     UBSan build $(BUILD)/host-san/vsh; a make check-full step, each run bounded
#                     by timeout.  The screenshots are kept in $(BUILD)/view/.

VIEW_PANEL_CHECK := $(BUILD)/host/tests/view_panel_check

$(VIEW_PANEL_CHECK): tests/view/panel_check.cpp
	@mkdir -p $(@D)
	$(CXX) -std=c++17 -O2 -Wall -Wextra -Werror $(OIIO_CFLAGS) $< $(OIIO_LIBS) -o $@

.PHONY: view-check
view-check: $(VIEW_PANEL_CHECK)
	@$(MAKE) --no-print-directory tools
	@$(MAKE) --no-print-directory SAN=1 tools
	@echo "== vsh view under Xvfb: $(BUILD)/host/vsh"
	@sh tests/view/run.sh $(BUILD)/host/vsh $(VIEW_PANEL_CHECK) $(BUILD)/view
	@echo "== vsh view under Xvfb: $(BUILD)/host-san/vsh (AddressSanitizer + UndefinedBehaviorSanitizer)"
	@sh tests/view/run.sh $(BUILD)/host-san/vsh $(VIEW_PANEL_CHECK) $(BUILD)/view-san

CHECK_FULL_STEPS += view-check
