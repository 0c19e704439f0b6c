//! Plain-text tables with aligned columns.

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Align {
    Left,
    Right,
}

#[derive(Debug, Clone, Default)]
pub struct Table {
    /// Header lines (one or more rows of column titles).
    headers: Vec<Vec<String>>,
    align: Vec<Align>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// A table whose first column is left-aligned and the others right-aligned.
    pub fn new(columns: usize) -> Self {
        let mut align = vec![Align::Right; columns];
        if let Some(first) = align.first_mut() {
            *first = Align::Left;
        }
        Self {
            headers: Vec::new(),
            align,
            rows: Vec::new(),
        }
    }

    /// Sets the alignment of column `column`.
    pub fn align(mut self, column: usize, align: Align) -> Self {
        self.align[column] = align;
        self
    }

    pub fn header<S: ToString>(&mut self, cells: impl IntoIterator<Item = S>) -> &mut Self {
        self.headers
            .push(cells.into_iter().map(|c| c.to_string()).collect());
        self
    }

    pub fn row<S: ToString>(&mut self, cells: impl IntoIterator<Item = S>) -> &mut Self {
        self.rows
            .push(cells.into_iter().map(|c| c.to_string()).collect());
        self
    }

    pub fn render(&self) -> String {
        let columns = self.align.len();
        let width = |s: &str| s.chars().count();
        let mut widths = vec![0; columns];
        for line in self.headers.iter().chain(&self.rows) {
            for (w, cell) in widths.iter_mut().zip(line) {
                *w = (*w).max(width(cell));
            }
        }
        let format_line = |line: &[String]| {
            let mut out = String::new();
            for (c, w) in widths.iter().enumerate() {
                let cell = line.get(c).map(String::as_str).unwrap_or("");
                let pad = " ".repeat(w - width(cell));
                if c > 0 {
                    out.push_str("  ");
                }
                match self.align[c] {
                    Align::Left => {
                        out.push_str(cell);
                        out.push_str(&pad);
                    }
                    Align::Right => {
                        out.push_str(&pad);
                        out.push_str(cell);
                    }
                }
            }
            out.truncate(out.trim_end().len());
            out.push('\n');
            out
        };
        let mut out = String::new();
        for h in &self.headers {
            out.push_str(&format_line(h));
        }
        if !self.headers.is_empty() {
            let total = widths.iter().sum::<usize>() + 2 * columns.saturating_sub(1);
            out.push_str(&"-".repeat(total));
            out.push('\n');
        }
        for r in &self.rows {
            out.push_str(&format_line(r));
        }
        out
    }
}
