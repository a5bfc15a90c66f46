scene "/etc/passwd"
