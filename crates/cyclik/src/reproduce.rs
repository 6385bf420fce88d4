//! `cyclik reproduce`: the paper's figures and table (coming next).
