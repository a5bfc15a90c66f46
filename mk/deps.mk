# mk/deps.mk — installs the Debian packages the build and the tests
# need, when they are missing (make deps; every target that compiles runs it).
#
# Included by the Makefile, which sets every variable used here.

# ---- set-up -----------------------------------------------------------------
# Installs what is missing, with apt-get as root or through sudo; elsewhere it
# names the packages and stops.
deps:
	@missing=""; for p in $(DEB_BUILD) $(DEB_TEST) $(DEB_EXTRA); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if ! command -v apt-get >/dev/null 2>&1; then \
	    echo "raystep: missing packages:$$missing"; \
	    echo "raystep: this system has no apt-get; install SDL2, cairo, pango, Lua 5.4, jansson, Criterion and pkg-config by hand"; exit 1; \
	  fi; \
	  if [ "$$(id -u)" = 0 ]; then SUDO=""; \
	  elif command -v sudo >/dev/null 2>&1; then SUDO="sudo"; \
	  else echo "raystep: missing packages:$$missing; run as root: apt-get install$$missing"; exit 1; fi; \
	  echo "raystep: installing$$missing"; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing >/dev/null || \
	  { echo "raystep: apt-get install$$missing failed"; exit 1; }; \
	fi
