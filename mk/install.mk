# mk/install.mk — make install and make uninstall (PREFIX, DESTDIR), and the
# Debian package (make deb).
#
# Included by the Makefile, which sets every variable used here.

install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/man/man1 \
	  $(DESTDIR)$(PREFIX)/share/man/pt_BR/man1 \
	  $(DESTDIR)$(PREFIX)/share/raystep/scenes $(DESTDIR)$(PREFIX)/share/raystep/lessons
	install -m 755 $(BIN) $(DESTDIR)$(PREFIX)/bin/raystep
	install -m 644 docs/raystep.1 $(DESTDIR)$(PREFIX)/share/man/man1/raystep.1
	install -m 644 docs/raystep.pt_BR.1 $(DESTDIR)$(PREFIX)/share/man/pt_BR/man1/raystep.1
	install -m 644 scenes/*.scene $(DESTDIR)$(PREFIX)/share/raystep/scenes/
	install -m 644 lessons/*.lua lessons/index $(DESTDIR)$(PREFIX)/share/raystep/lessons/
	install -d $(DESTDIR)$(PREFIX)/include/raystep $(DESTDIR)$(PREFIX)/share/raystep/students
	install -m 644 include/raystep/student.h $(DESTDIR)$(PREFIX)/include/raystep/
	install -m 644 students/starter.c $(DESTDIR)$(PREFIX)/share/raystep/students/
	for m in $(MO); do l=$${m#$(BUILD)/locale/}; l=$${l%%/*}; \
	  install -d $(DESTDIR)$(PREFIX)/share/locale/$$l/LC_MESSAGES && \
	  install -m 644 $$m $(DESTDIR)$(PREFIX)/share/locale/$$l/LC_MESSAGES/raystep.mo || exit 1; done
	install -d $(DESTDIR)$(PREFIX)/share/applications $(DESTDIR)$(PREFIX)/share/metainfo \
	  $(DESTDIR)$(PREFIX)/share/icons/hicolor/scalable/apps
	install -m 644 data/$(APP_ID).desktop $(DESTDIR)$(PREFIX)/share/applications/
	install -m 644 data/$(APP_ID).metainfo.xml $(DESTDIR)$(PREFIX)/share/metainfo/
	install -m 644 data/$(APP_ID).svg $(DESTDIR)$(PREFIX)/share/icons/hicolor/scalable/apps/
	install -d $(DESTDIR)$(PREFIX)/share/doc/raystep
	install -m 644 LICENSE $(DESTDIR)$(PREFIX)/share/doc/raystep/copyright

uninstall:
	rm -f $(DESTDIR)$(PREFIX)/include/raystep/student.h
	rmdir $(DESTDIR)$(PREFIX)/include/raystep 2>/dev/null || true
	rm -f $(DESTDIR)$(PREFIX)/bin/raystep $(DESTDIR)$(PREFIX)/share/man/man1/raystep.1 \
	  $(DESTDIR)$(PREFIX)/share/man/pt_BR/man1/raystep.1
	rm -f $(DESTDIR)$(PREFIX)/share/applications/$(APP_ID).desktop \
	  $(DESTDIR)$(PREFIX)/share/metainfo/$(APP_ID).metainfo.xml \
	  $(DESTDIR)$(PREFIX)/share/icons/hicolor/scalable/apps/$(APP_ID).svg
	rm -rf $(DESTDIR)$(PREFIX)/share/raystep $(DESTDIR)$(PREFIX)/share/doc/raystep
	for p in $(PO_SRC); do l=$${p#po/}; rm -f $(DESTDIR)$(PREFIX)/share/locale/$${l%.po}/LC_MESSAGES/raystep.mo; done

# A Debian package for lab machines (`apt install ./raystep_*.deb`): the
# build installed for PREFIX=/usr into a staging tree (the program finds its
# files beside itself, src/base/where.h, so no second build is needed);
# Depends are the libraries the binary links, as dpkg-shlibdeps finds them,
# and the font the panels are set in.
DEB_ARCH  = $(shell dpkg --print-architecture 2>/dev/null)
DEB_FILE  = $(BUILD)/raystep_$(VERSION)_$(DEB_ARCH).deb
deb: deps
	rm -rf $(BUILD)/deb/stage
	$(MAKE) PREFIX=/usr DESTDIR=$(CURDIR)/$(BUILD)/deb/stage install
	mkdir -p $(BUILD)/deb/stage/DEBIAN $(BUILD)/deb/shlibs/debian $(BUILD)
	printf 'Source: raystep\n\nPackage: raystep\nArchitecture: any\n' >$(BUILD)/deb/shlibs/debian/control
	cd $(BUILD)/deb/shlibs && dpkg-shlibdeps -O $(CURDIR)/$(BUILD)/deb/stage/usr/bin/raystep \
	  | sed -n 's/^shlibs:Depends=//p' >../depends
	test -s $(BUILD)/deb/depends
	{ echo "Package: raystep"; echo "Version: $(VERSION)"; echo "Architecture: $(DEB_ARCH)"; \
	  echo "Maintainer: raystep <raystep@localhost>"; \
	  echo "Depends: $$(cat $(BUILD)/deb/depends), fonts-dejavu-core"; \
	  echo "Section: education"; echo "Priority: optional"; \
	  echo "Installed-Size: $$(du -sk $(BUILD)/deb/stage/usr | cut -f1)"; \
	  echo "Description: the ray-casting lecture as a step-by-step visual debugger"; \
	  echo " raystep runs the ray-casting lecture one ray at a time: the picture built"; \
	  echo " pixel by pixel, the lecture's figure in 3D with the current ray, the scan"; \
	  echo " loop and the intersection equations with live numbers."; } >$(BUILD)/deb/stage/DEBIAN/control
	dpkg-deb --root-owner-group --build $(BUILD)/deb/stage $(DEB_FILE)
