"""--help and the usage message of the scripts of apps/: check_usage(__doc__, count) prints the
script's docstring and exits 0 for -h or --help, and prints it to stderr and exits 2 when fewer
than `count` arguments are given."""
import sys


def check_usage(doc, count):
    args = sys.argv[1:]
    if args[:1] in (["-h"], ["--help"]):
        print(doc.strip())
        sys.exit(0)
    if len(args) < count:
        sys.stderr.write(doc.strip() + "\n")
        sys.exit(2)
