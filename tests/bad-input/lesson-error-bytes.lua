-- a lesson whose error message holds raw bytes and a terminal escape
error("ÿ[31m")
