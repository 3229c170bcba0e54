# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Sourced by make-pr.sh and make-fix-branches.sh: the identity of the commits they make in an OMPL checkout.
# export_commit_identity CHECKOUT: GIT_AUTHOR_NAME/EMAIL and GIT_COMMITTER_NAME/EMAIL from the environment, else the
# checkout's user.name/user.email, else "ARC Nav authors <arcnav@users.noreply.github.com>". No configuration changes.
export_commit_identity() {
    local checkout="$1"
    export GIT_AUTHOR_NAME="${GIT_AUTHOR_NAME:-$(git -C "$checkout" config user.name || echo "ARC Nav authors")}"
    export GIT_AUTHOR_EMAIL="${GIT_AUTHOR_EMAIL:-$(git -C "$checkout" config user.email ||
        echo "arcnav@users.noreply.github.com")}"
    export GIT_COMMITTER_NAME="${GIT_COMMITTER_NAME:-$GIT_AUTHOR_NAME}"
    export GIT_COMMITTER_EMAIL="${GIT_COMMITTER_EMAIL:-$GIT_AUTHOR_EMAIL}"
}
